#pragma once
// The thesis's numerical study (chapter 3, Tables 3.6 and 4.7): substructure 2 of the
// Magellan prototype, the windward leg on the Franklin foundation from the spudcan (0 m) to
// its 60 m node, wholly under 92 m of water. It is measured by the interface node's three
// accelerations and the horizontal acceleration of every internal node. Shared by the
// study program (bench/prototype_study.cpp) and its tests.
#include <vector>

#include "core/analysis/response.h"
#include "core/identification/objectives.h"
#include "core/identification/reduced_substructure.h"
#include "core/identification/synthetic_record.h"
#include "core/model/builtin_rigs.h"

namespace spud::ident {

struct PrototypeSubstructure2 {
  static constexpr double kInterfaceHeight = 60.0;
  PrototypeSubstructure2();

  RigSpec rig;
  std::vector<Location> stations;  // the internal nodes of the windward leg below the interface
  FrameModel model;                // the complete jack-up, with a node at every station
  StructuralMatrices matrices;
  std::vector<OutputSpec> internal;  // acceleration_x at every station
  SubstructureParameters truth;      // the rig's support kr and Rayleigh damping

  // One JONSWAP realisation of the Franklin sea (synthesizeWaveRecord).
  SubstructureRecord record(const WaveRecordOptions& o) const;
  // The identification's model of substructure 2 (windward leg below the interface).
  ReducedSubstructure reduced() const;
};

// The study's objective settings: band 0.04-3 Hz (below the first fixed-interface mode,
// 3.43 Hz), 30 s excluded at the start, 5 s at the end.
ObjectiveOptions prototypeObjectiveOptions();

}  // namespace spud::ident
