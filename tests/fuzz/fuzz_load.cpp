// libFuzzer target for one loader format, chosen at compile time by HCUT_FUZZ_EXT (the extension)
// and HCUT_FUZZ_STRUCTURED (binary formats: besides raw bytes, some inputs get a
// well-formed header built around them, so the fuzzer also explores the body of binary files).
// Structured inputs are those starting with a 0 byte, which no text header and no seed file does.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_common.h"

#ifndef HCUT_FUZZ_EXT
#error "HCUT_FUZZ_EXT must name the extension"
#endif
#ifndef HCUT_FUZZ_STRUCTURED
#define HCUT_FUZZ_STRUCTURED 0
#endif

namespace {

// 0: raw bytes; 1: binary PLY body; 2: binary STL body.
constexpr int kStructured = HCUT_FUZZ_STRUCTURED;

std::vector<uint8_t> structured(const uint8_t* data, size_t size) {
  std::vector<uint8_t> out;
  if (kStructured == 1) {
    // Header with small counts taken from the input; the rest is the body as it is.
    const int nv = size > 1 ? data[1] % 32 : 0;
    const int nf = size > 2 ? data[2] % 32 : 0;
    const bool dbl = size > 3 && (data[3] & 1);
    const bool big = size > 3 && (data[3] & 2);
    const char* idx = size > 3 && (data[3] & 4) ? "uint" : "int";
    std::string h = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex " + std::to_string(nv) + "\n";
    for (const char* c : {"x", "y", "z"}) h += std::string("property ") + (dbl ? "double " : "float ") + c + "\n";
    h += "element face " + std::to_string(nf) + "\nproperty list uchar " + idx + " vertex_indices\nend_header\n";
    out.assign(h.begin(), h.end());
    if (size > 4) out.insert(out.end(), data + 4, data + size);
  } else if (kStructured == 2) {
    // 80-byte header, the facet count that matches the body (so the file is read as binary).
    const size_t body = size > 1 ? size - 1 : 0;
    const uint32_t n = static_cast<uint32_t>(body / 50);
    out.assign(80, ' ');
    const uint8_t* c = reinterpret_cast<const uint8_t*>(&n);
    out.insert(out.end(), c, c + 4);
    if (n) out.insert(out.end(), data + 1, data + 1 + 50 * static_cast<size_t>(n));
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 20)) return 0;
  if (kStructured != 0 && size > 0 && data[0] == 0) {
    const std::vector<uint8_t> bytes = structured(data, size);
    hcut::fuzz::load_and_check(bytes.data(), bytes.size(), HCUT_FUZZ_EXT);
  } else {
    hcut::fuzz::load_and_check(data, size, HCUT_FUZZ_EXT);
  }
  return 0;
}
