#include "app/cli/command_registry.h"

namespace spud::cli {
namespace {
std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> r;  // function-local: safe across translation units
  return r;
}
}  // namespace

bool registerCommand(Command c) {
  const std::string name = c.name;
  registry()[name] = std::move(c);
  return true;
}

const std::map<std::string, Command>& commands() { return registry(); }

}  // namespace spud::cli
