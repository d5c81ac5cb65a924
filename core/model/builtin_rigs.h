#pragma once
// The built-in rigs: the lab's 1:210 model (as a complete default session) and the
// Magellan prototype jack-up of thesis chapter 2 with its two foundations.
#include <string>
#include <vector>

#include "core/session/session.h"

namespace spud {

enum class PrototypeFoundation { Franklin, Elgin, Pinned, Fixed };

// Names accepted by builtinSession: lab-1to210, prototype-franklin, prototype-elgin,
// prototype-pinned, prototype-fixed.
std::vector<std::string> builtinRigNames();

// A session holding the built-in rig (the lab rig comes with its channel map and
// identification block as in session-v1.md). Throws InputError for an unknown name.
Session builtinSession(const std::string& name);

// The 1:210 laboratory rig (thesis Tables 5.1-5.3, session-v1.md example).
RigSpec labRig1to210();

// Magellan jack-up (thesis Fig. 2.4, Table 2.1): single windward leg and the two leeward
// legs as one beam of multiplicity 2 at 42 m, hull as a 42 m beam carrying its 13650 t,
// spudcan masses at the leg bases, added mass below the 92 m water line, P-delta from a
// third of the hull weight per physical leg, and Rayleigh damping giving `zeta` (3% for
// Franklin, 3.5% for Elgin unless given) on the first two modes.
RigSpec prototypeRig(PrototypeFoundation f);

}  // namespace spud
