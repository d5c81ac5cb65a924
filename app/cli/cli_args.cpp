#include "app/cli/cli_args.h"

#include <cerrno>
#include <cstdlib>

namespace spud::cli {

CliArgs::CliArgs(const std::vector<std::string>& argv, const std::set<std::string>& flags,
                 const std::set<std::string>& options) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.size() < 3 || a.rfind("--", 0) != 0) {
      positionals_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    const auto eq = name.find('=');
    const bool inlineValue = eq != std::string::npos;
    if (inlineValue) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (flags.count(name)) {
      if (inlineValue) throw UsageError{"option --" + name + " takes no value"};
      flags_.insert(name);
    } else if (options.count(name)) {
      if (!inlineValue) {
        if (i + 1 >= argv.size()) throw UsageError{"option --" + name + " needs a value"};
        value = argv[++i];
      }
      options_[name] = value;
    } else {
      throw UsageError{"unknown option --" + name};
    }
  }
}

std::optional<std::string> CliArgs::option(const std::string& name) const {
  auto it = options_.find(name);
  if (it == options_.end()) return std::nullopt;
  return it->second;
}

std::string CliArgs::option(const std::string& name, const std::string& fallback) const {
  return option(name).value_or(fallback);
}

double CliArgs::number(const std::string& name, double fallback) const {
  const auto v = option(name);
  if (!v) return fallback;
  char* end = nullptr;
  const double d = std::strtod(v->c_str(), &end);
  if (end == v->c_str() || *end != '\0') throw UsageError{"--" + name + " expects a number, got '" + *v + "'"};
  return d;
}

std::optional<std::pair<double, double>> CliArgs::numberPair(const std::string& name, const std::string& shape) const {
  const auto v = option(name);
  if (!v) return std::nullopt;
  const auto comma = v->find(',');
  if (comma == std::string::npos) throw UsageError{"--" + name + " expects " + shape + ", got '" + *v + "'"};
  auto parse = [&](const std::string& text) {
    char* end = nullptr;
    errno = 0;
    const double d = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || errno == ERANGE) throw UsageError{"--" + name + " expects a number, got '" + text + "'"};
    return d;
  };
  return std::pair{parse(v->substr(0, comma)), parse(v->substr(comma + 1))};
}

long CliArgs::integer(const std::string& name, long fallback) const {
  const auto v = option(name);
  if (!v) return fallback;
  char* end = nullptr;
  const long d = std::strtol(v->c_str(), &end, 10);
  if (end == v->c_str() || *end != '\0') throw UsageError{"--" + name + " expects an integer, got '" + *v + "'"};
  return d;
}

}  // namespace spud::cli
