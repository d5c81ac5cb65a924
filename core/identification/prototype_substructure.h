#pragma once
// The thesis's numerical study on the prototype (chapter 3, Table 3.6): substructure 2,
// the Magellan jack-up's windward leg from the spudcan (0 m) to its mid-height node (60 m),
// wholly submerged in 92 m of water, loaded by JONSWAP waves along its length. Its
// support's rotational fixity is identified from accelerations alone: the interface node's
// three and the horizontal ones of the five internal nodes, the wave loads unknown
// (predictor_corrector.h). The records are simulated by Newmark on the complete jack-up at
// the study's step, with the wave loads lumped on the nodes' horizontal DOFs (the
// predictor-corrector's assumption: the consistent nodal moments of the distributed load
// are dropped from the truth).
#include <cstdint>
#include <vector>

#include "core/analysis/substructure.h"
#include "core/hydro/jonswap.h"
#include "core/identification/predictor_corrector.h"
#include "core/model/builtin_rigs.h"
#include "core/model/damping.h"
#include "core/model/frame_model.h"

namespace spud::ident {

struct PrototypeCase {
  RigSpec rig;
  FrameModel model;
  StructuralMatrices matrices;
  Substructure sub;                     // at the rig's support kr
  double supportKr = 0.0;               // the truth, N m/rad
  Eigen::Index krDof = -1;              // the support rotation among the internal DOFs
  double beta = 0.0;                    // Rayleigh: C changes with kr by beta dkr
  std::vector<Eigen::Index> measured;   // internal horizontal DOFs with an accelerometer
  std::vector<bool> loaded;             // internal DOFs the waves load (the horizontal ones)
};

PrototypeCase prototypeSubstructure2(PrototypeFoundation foundation = PrototypeFoundation::Franklin);

// The substructure's matrices at support fixity kr (the spring's stiffness and its share of
// the stiffness-proportional damping changed).
Substructure substructureAtKr(const PrototypeCase& c, double kr);

struct PrototypeRecord {
  double dt = 0.0;
  Eigen::MatrixXd interface;  // 3 x steps: a_x, a_y, angular acceleration of the 60 m node
  Eigen::MatrixXd internal;   // measured.size() x steps: horizontal accelerations
  Eigen::MatrixXd loads;      // the true internal loads P_r (n_r x steps), for checks
};

// `steps` samples at `dt` after `spinUp` samples of the same sea (so the record does not
// start at rest), with `noisePct` % of each channel's RMS added as white Gaussian noise.
PrototypeRecord simulatePrototypeRecord(const PrototypeCase& c, const hydro::SeaState& sea, double dt, Eigen::Index steps,
                                        Eigen::Index spinUp, double noisePct, std::uint64_t seed);

// Eq. 3.5 on the prototype: 1 / (c + sum over the measured channels and the samples from
// `skip` of (a^meas - a^sim)^2 / E[(a^meas)^2]), a^sim from outputOnlyResponse at kr
// (`correct` false: the loads taken as zero).
// Both signals pass the same zero-phase band filter [bandLowHz, bandHighHz] first: noise on
// the interface accelerations, integrated twice, drifts the interface displacement at the
// lowest frequencies.
struct PrototypeFit {
  Eigen::Index skip = 300;
  double bandLowHz = 0.04, bandHighHz = 3.0;
  bool correct = true;
};
double prototypeFitness(const PrototypeCase& c, const PrototypeRecord& r, double kr, const PrototypeFit& fit);

}  // namespace spud::ident
