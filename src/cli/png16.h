// A 16-bit RGB PNG encoder (PNG specification, W3C 2003: signature, IHDR with bit depth 16 and
// colour type 2, one IDAT of zlib-compressed scanlines with filter type 0, IEND; samples
// big-endian). zlib (Debian's zlib1g-dev) does the deflate and the chunk CRCs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hcut::cli {

// rgb holds width * height * 3 samples, row by row from the top. Returns the file's bytes.
// Throws std::invalid_argument on a size mismatch, std::runtime_error if zlib fails.
std::string encode_png_rgb16(int width, int height, const std::vector<uint16_t>& rgb);

}  // namespace hcut::cli
