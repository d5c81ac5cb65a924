#pragma once
// Synthetic shaker records computed by the complete structural model, for tests and
// benchmarks of identification: a band-limited random force on the hull, responses by the
// exact transfer functions on a zero-padded spectrum (so no time-step error), a stretch
// of excitation before the record starts (so the substructure's initial state is unknown,
// as in the lab), and optional white measurement noise as a percent of each channel's RMS.
#include <cstdint>
#include <vector>

#include "core/analysis/response.h"
#include "core/hydro/jonswap.h"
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

// Interface at (leg, interfaceHeight); `internal` are the internal accelerometers. The
// record does not carry its noise level (as a record of unknown floor).
SubstructureRecord synthesizeRecord(const FrameModel& model, const StructuralMatrices& s, int leg, double interfaceHeight,
                                    const std::vector<OutputSpec>& internal, const SyntheticRecordOptions& o);

// The same for a jack-up in waves (the thesis's numerical study, chapter 3): one JONSWAP
// realisation of the sea's nodal forces (hydro::WaveLoading, lumped on the nodes' horizontal
// and vertical DOFs: the consistent nodal moments dropped), responses by the complete
// model's exact transfer functions on a zero-padded spectrum. The loads also act inside the
// substructure, where the identification takes them as zero. The record carries its noise
// as whiteNoiseRms.
struct WaveRecordOptions {
  double sampleRate = 10.0;        // the study's 0.1 s step
  Eigen::Index samples = 4096;
  Eigen::Index preSamples = 600;   // the same sea before the record starts
  double noisePercent = 0.0;       // of each channel's clean RMS, on every channel
  std::uint64_t seed = 1;
};
SubstructureRecord synthesizeWaveRecord(const FrameModel& model, const StructuralMatrices& s, const hydro::SeaState& sea, int leg,
                                        double interfaceHeight, const std::vector<OutputSpec>& internal, const WaveRecordOptions& o);

}  // namespace spud::ident
