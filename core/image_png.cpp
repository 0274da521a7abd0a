#include "image_png.h"

#include <cerrno>
#include <cstdio>
#include <cstring>

// stb is third-party code: its implementation is compiled here once, without our warnings.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO  // files are written below, where errors keep their reason
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb_image_write.h>
#pragma GCC diagnostic pop

namespace bl {

namespace {
void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  const auto* p = static_cast<const uint8_t*>(data);
  out->insert(out->end(), p, p + size);
}
}  // namespace

Status writePng(const std::string& path, int w, int h, const std::vector<uint8_t>& rgba) {
  auto fail = [&](const std::string& why) { return Error{path + ": cannot write PNG: " + why}; };
  if (w <= 0 || h <= 0) return fail("empty image");
  if (rgba.size() != size_t(w) * size_t(h) * 4) return fail("pixel buffer size does not match");
  // Encode in memory, then write with stdio, so that a file error comes with its reason.
  std::vector<uint8_t> png;
  if (!stbi_write_png_to_func(appendBytes, &png, w, h, 4, rgba.data(), w * 4))
    return fail("encoding failed");
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return fail(std::strerror(errno));
  size_t written = std::fwrite(png.data(), 1, png.size(), f);
  int writeErr = written == png.size() ? 0 : errno;
  if (std::fclose(f) != 0 && writeErr == 0) writeErr = errno ? errno : EIO;
  if (written != png.size() || writeErr) return fail(std::strerror(writeErr ? writeErr : EIO));
  return Ok{};
}

}  // namespace bl
