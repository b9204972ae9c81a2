// The cut that `hcut cut --json` printed (its "cut_edges", pairs of input vertex indices), for the
// end-to-end tests that re-open the input along it independently.
#pragma once

#include <array>
#include <vector>

#include "support/mini_json.h"

namespace hcut::test_support {

inline std::vector<std::array<int, 2>> printed_cut_edges(const testjson::Value& json) {
  std::vector<std::array<int, 2>> out;
  for (const auto& e : json["cut_edges"].arr) out.push_back({e[0].integer(), e[1].integer()});
  return out;
}

}  // namespace hcut::test_support
