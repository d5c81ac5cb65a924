#pragma once
// How spudlab-cli commands find their session: a session folder / session.json path, or
// a built-in rig by name (--rig lab-1to210 | prototype-franklin | ...).
#include <string>
#include <vector>

#include "app/cli/cli_args.h"
#include "core/session/session.h"

namespace spud::cli {

// The first positional is SESSION_OR_RIG: a folder, a session.json, or a built-in rig's
// name; --rig NAME overrides it. Throws UsageError when neither is given.
Session loadSessionOrRig(const CliArgs& args);

}  // namespace spud::cli
