// Appends a value's bytes to a string, for tests that build binary PLY and STL files byte by byte.
#pragma once

#include <algorithm>
#include <cstring>
#include <string>

namespace hcut::test_support {

// Little-endian on this machine's order as it is; big_endian reverses the bytes.
template <class T>
void put(std::string& s, T v, bool big_endian = false) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big_endian) std::reverse(b, b + sizeof(T));
  s.append(b, sizeof(T));
}

}  // namespace hcut::test_support
