// fuzz_atlas_file.cpp — libFuzzer target for the .brk reader (core/atlas_file.h). Any bytes:
// decodeAtlas returns an atlas or a one-line reason, never crashes. An atlas it accepts passes
// checkAtlas and encodes back to exactly the input (the format has one encoding per atlas).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "core/atlas_file.h"
#include "fuzz_require.h"

namespace {
void require(bool ok, const char* what) {
  fuzzRequire(ok, "fuzz_atlas_file", what);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto atlas = bl::decodeAtlas(data, size);
  if (!atlas) {
    require(!atlas.error().empty() && atlas.error().find('\n') == std::string::npos,
            "error is empty or not one line");
    return 0;
  }
  require(bl::checkAtlas(*atlas).ok(), "decoded atlas fails checkAtlas");
  require(bl::atlasFileBytes(*atlas) == size, "atlasFileBytes differs from the input size");
  const std::string bytes = bl::encodeAtlas(*atlas);
  require(bytes.size() == size && std::memcmp(bytes.data(), data, size) == 0,
          "encodeAtlas(decodeAtlas(x)) != x");
  return 0;
}
