// A small PNG writer (8-bit RGB), so that a heat map can be embedded in an SVG as a data: URI:
// per-row PNG filters chosen by the minimum-sum heuristic, the chunks written here, deflate and
// CRC from zlib.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace kinegen::plot {

// rgb: width * height * 3 bytes, rows top to bottom. Returns the PNG file's bytes.
std::string encode_png_rgb(int width, int height, const std::vector<uint8_t>& rgb);

// zlib stream (RFC 1950) of the bytes, zlib's deflate at its best compression.
std::string zlib_compress(const std::string& bytes);

std::string base64(const std::string& bytes);

}  // namespace kinegen::plot
