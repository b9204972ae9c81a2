// A small argument parser for the hcut subcommands: positional arguments and --flag [value].
// Usage errors throw UsageError (exit code 2); bad input throws hcut::InputError (exit code 1).
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace hcut::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  // value_flags take a value ("--source 3"); switch_flags do not ("--json"). Anything else starting
  // with "--" is a usage error, as is a value flag given twice or without its value.
  Args(int argc, char** argv, const std::set<std::string>& value_flags, const std::set<std::string>& switch_flags);

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& flag) const;
  std::string get(const std::string& flag, const std::string& fallback = "") const;
  // Parse helpers: throw UsageError naming the flag when the value is not a valid number.
  int get_int(const std::string& flag, int fallback) const;
  double get_double(const std::string& flag, double fallback) const;
  // "--sources 1,2,3" -> {1,2,3}
  std::vector<int> get_int_list(const std::string& flag) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::set<std::string> switches_;
};

// Parses a whole string as an int / double; throws UsageError mentioning `what` otherwise.
int parse_int(const std::string& text, const std::string& what);
double parse_double(const std::string& text, const std::string& what);

}  // namespace hcut::cli
