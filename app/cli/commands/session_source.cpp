#include "app/cli/commands/session_source.h"

#include <algorithm>
#include <filesystem>

#include "core/model/builtin_rigs.h"

namespace spud::cli {

Session loadSessionOrRig(const CliArgs& args) {
  if (const auto rig = args.option("rig")) return builtinSession(*rig);
  if (args.positionals().empty()) throw UsageError{"give a session folder, a session.json or --rig NAME"};
  const std::string& what = args.positionals().front();
  const auto names = builtinRigNames();
  if (!std::filesystem::exists(what) && std::find(names.begin(), names.end(), what) != names.end())
    return builtinSession(what);
  return readSession(what);
}

}  // namespace spud::cli
