#pragma once
// Synthetic shaker records computed by the complete structural model, for tests and
// benchmarks of identification: a band-limited random force on the hull, responses by the
// exact transfer functions on a zero-padded spectrum (so no time-step error), a stretch
// of excitation before the record starts (so the substructure's initial state is unknown,
// as in the lab), and optional white measurement noise as a percent of each channel's RMS.
#include <cstdint>
#include <vector>

#include "core/analysis/response.h"
#include "core/identification/record.h"
#include "core/model/damping.h"

namespace spud::ident {

struct SyntheticRecordOptions {
  double sampleRate = 2000.0;
  Eigen::Index samples = 4096;
  Eigen::Index preSamples = 2000;  // excitation before the record starts
  double forceLowHz = 0.0, forceHighHz = 1000.0, forceRms = 5.0;
  double noisePercent = 0.0;        // of each channel's clean RMS, on every channel
  std::uint64_t seed = 1;
};

// Interface at (leg, interfaceHeight); `internal` are the internal accelerometers.
SubstructureRecord synthesizeRecord(const FrameModel& model, const StructuralMatrices& s, int leg, double interfaceHeight,
                                    const std::vector<OutputSpec>& internal, const SyntheticRecordOptions& o);

}  // namespace spud::ident
