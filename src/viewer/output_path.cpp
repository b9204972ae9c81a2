#include "viewer/output_path.h"

#include <stdexcept>
#include <string>

namespace hcut::view {
namespace fs = std::filesystem;

fs::path unique_output_path(const fs::path& chosen) {
  std::error_code ec;
  const fs::path abs = fs::absolute(chosen, ec).lexically_normal();
  const fs::path p = ec ? chosen : abs;
  if (!fs::exists(p, ec)) return p;
  const std::string stem = p.stem().string(), ext = p.extension().string();
  for (int i = 2; i < 10000; ++i) {
    fs::path q = p.parent_path() / (stem + "-" + std::to_string(i) + ext);
    if (!fs::exists(q, ec)) return q;
  }
  throw std::runtime_error(p.string() + ": no free file name (" + stem + "-2" + ext + " .. -9999 exist)");
}

}  // namespace hcut::view
