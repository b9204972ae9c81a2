#include "cli/cli_args.h"

#include <cerrno>
#include <cstdlib>
#include <sstream>

namespace hcut::cli {

Args::Args(int argc, char** argv, const std::set<std::string>& value_flags, const std::set<std::string>& switch_flags) {
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--", 0) == 0 && a.size() > 2) {
      if (switch_flags.count(a)) {
        switches_.insert(a);
      } else if (value_flags.count(a)) {
        if (i + 1 >= argc) throw UsageError(a + " needs a value");
        if (values_.count(a)) throw UsageError(a + " given twice");
        values_[a] = argv[++i];
      } else {
        throw UsageError("unknown option " + a);
      }
    } else {
      positional_.push_back(a);
    }
  }
}

bool Args::has(const std::string& flag) const { return switches_.count(flag) || values_.count(flag); }

std::string Args::get(const std::string& flag, const std::string& fallback) const {
  auto it = values_.find(flag);
  return it == values_.end() ? fallback : it->second;
}

int parse_int(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < -2147483647L || v > 2147483647L)
    throw UsageError(what + ": '" + text + "' is not an integer");
  return static_cast<int>(v);
}

double parse_double(const std::string& text, const std::string& what) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE) throw UsageError(what + ": '" + text + "' is not a number");
  return v;
}

int Args::get_int(const std::string& flag, int fallback) const {
  auto it = values_.find(flag);
  return it == values_.end() ? fallback : parse_int(it->second, flag);
}

double Args::get_double(const std::string& flag, double fallback) const {
  auto it = values_.find(flag);
  return it == values_.end() ? fallback : parse_double(it->second, flag);
}

std::vector<int> Args::get_int_list(const std::string& flag) const {
  std::vector<int> out;
  auto it = values_.find(flag);
  if (it == values_.end()) return out;
  std::stringstream ss(it->second);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(parse_int(item, flag));
  if (out.empty()) throw UsageError(flag + " needs a comma-separated list of integers");
  return out;
}

}  // namespace hcut::cli
