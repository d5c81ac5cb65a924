#pragma once
// Registry of spudlab-cli subcommands. Each commands/<name>.cpp defines one and
// registers it at static-initialisation time:
//
//   static const bool registered = spud::cli::registerCommand({
//       "modes", "natural frequencies and mode shapes", "modes SESSION_OR_RIG [--json] ...",
//       {"json", "substructure"}, {"rig"}, &runModes});
//
// The command writes its single JSON document (or text) to `out` and diagnostics to
// `err`; it returns the exit code. spud::Error exceptions are caught by main.
#include <functional>
#include <iosfwd>
#include <map>
#include <set>
#include <string>

#include "app/cli/cli_args.h"

namespace spud::cli {

struct Command {
  std::string name;
  std::string summary;
  std::string usage;
  std::set<std::string> flags;
  std::set<std::string> options;
  std::function<int(const CliArgs&, std::ostream& out, std::ostream& err)> run;
};

bool registerCommand(Command c);
const std::map<std::string, Command>& commands();

}  // namespace spud::cli
