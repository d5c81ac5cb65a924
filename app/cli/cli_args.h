#pragma once
// Command-line arguments of one spudlab-cli subcommand: positionals, boolean flags and
// valued options, checked against what the subcommand declares so that a typo gets a
// clear "unknown option" instead of being ignored.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace spud::cli {

class CliArgs {
 public:
  // `flags` take no value (--json); `options` take one (--rig NAME or --rig=NAME).
  CliArgs(const std::vector<std::string>& argv, const std::set<std::string>& flags,
          const std::set<std::string>& options);

  const std::vector<std::string>& positionals() const { return positionals_; }
  bool flag(const std::string& name) const { return flags_.count(name) > 0; }
  std::optional<std::string> option(const std::string& name) const;
  std::string option(const std::string& name, const std::string& fallback) const;
  double number(const std::string& name, double fallback) const;
  long integer(const std::string& name, long fallback) const;
  // --NAME A,B as two numbers (a band, a time window); `shape` says what is expected, e.g.
  // "LOW,HIGH in Hz". Absent: nullopt.
  std::optional<std::pair<double, double>> numberPair(const std::string& name, const std::string& shape) const;

 private:
  std::vector<std::string> positionals_;
  std::set<std::string> flags_;
  std::map<std::string, std::string> options_;
};

// Thrown for a malformed command line; main prints it with the command's usage.
struct UsageError {
  std::string message;
};

}  // namespace spud::cli
