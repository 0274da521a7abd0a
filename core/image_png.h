// image_png.h — writing 8-bit RGBA images as PNG (stb_image_write).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "result.h"

namespace bl {

// rgba: w * h * 4 bytes, row 0 at the top. Error: "<path>: cannot write PNG: <reason>".
Status writePng(const std::string& path, int w, int h, const std::vector<uint8_t>& rgba);

}  // namespace bl
