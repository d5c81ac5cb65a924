// spudlab-cli: headless front end of SpudLab. Dispatches to the registered subcommands.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/command_registry.h"
#include "core/util/error.h"

namespace {

void printHelp(std::ostream& os) {
  os << "SpudLab " << SPUDLAB_VERSION << " - jack-up model test identification\n"
     << "usage: spudlab-cli <command> [arguments]   (spudlab-cli <command> --help for details)\n\ncommands:\n";
  for (const auto& [name, c] : spud::cli::commands()) os << "  " << name << std::string(12 - std::min<size_t>(11, name.size()), ' ') << c.summary << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printHelp(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "spudlab-cli " << SPUDLAB_VERSION << "\n";
    return 0;
  }
  const auto& cmds = spud::cli::commands();
  const auto it = cmds.find(args[0]);
  if (it == cmds.end()) {
    std::cerr << "spudlab-cli: unknown command '" << args[0] << "'\n";
    printHelp(std::cerr);
    return 2;
  }
  const spud::cli::Command& cmd = it->second;
  std::vector<std::string> rest(args.begin() + 1, args.end());
  for (const auto& a : rest)
    if (a == "--help" || a == "-h") {
      std::cout << "usage: spudlab-cli " << cmd.usage << "\n";
      return 0;
    }
  try {
    const spud::cli::CliArgs parsed(rest, cmd.flags, cmd.options);
    return cmd.run(parsed, std::cout, std::cerr);
  } catch (const spud::cli::UsageError& e) {
    std::cerr << "spudlab-cli " << cmd.name << ": " << e.message << "\nusage: spudlab-cli " << cmd.usage << "\n";
    return 2;
  } catch (const spud::InputError& e) {
    std::cerr << "spudlab-cli " << cmd.name << ": " << e.what() << "\n";
    return 1;
  } catch (const spud::NumericalError& e) {
    std::cerr << "spudlab-cli " << cmd.name << ": numerical problem: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "spudlab-cli " << cmd.name << ": " << e.what() << "\n";
    return 1;
  }
}
