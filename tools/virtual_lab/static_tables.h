#pragma once
// The static tests of a virtual-lab session, as the technician writes them:
// static/springs.csv (support, force_kN, d1_mm, d2_mm) and static/legs.csv
// (test, mass_kg, d1_mm, d2_mm), with transducer noise and the rounding of the printed
// table (calibration/static/springs_csv.h and legs_csv.h read them).
#include <string>

#include "core/util/rng.h"
#include "tools/virtual_lab/vlab_case.h"

namespace spud::vlab {

// Spring-support table: each truth support kr of the case loaded at the plate edge;
// theta = F a / kr, the two transducers read theta a (1 +- tilt) + noise.
std::string springsCsv(const StaticSettings& s, Rng& rng);

// Leg sway table: dead weights m g at the hull with the supports blocked, hull corner
// displacements m g * compliance (m/N, from the truth model) + noise.
std::string legsCsv(const StaticSettings& s, double compliance, Rng& rng);

}  // namespace spud::vlab
