#pragma once
// The whole drive of one excitation file: core signal -> crest limiting with spectrum
// repair -> fades -> level -> quantization -> tail of zeros. Deterministic: the same
// options and seed give the same samples (FFTW plans are made with FFTW_ESTIMATE and all
// randomness comes from spud::Rng).
#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "acquisition/excitation/crest_limiter.h"
#include "acquisition/excitation/excitation_options.h"
#include "acquisition/excitation/signal_stats.h"

namespace spud::acq {

struct Excitation {
  std::uint64_t seed = 0;
  // Every sample of the file in FS units, already quantized to the options' format
  // (what libsndfile will read back): record followed by the tail of zeros.
  Eigen::VectorXd samples;
  Eigen::Index recordSamples = 0;  // before the tail
  Eigen::Index tailSamples = 0;
  Eigen::Index rampSamples = 0;
  // Multisine: the exactly periodic part starts at periodStart and holds `periods`
  // periods of periodSamples (the fades sit outside it, on periodic extensions).
  Eigen::Index periodStart = 0;
  Eigen::Index periodSamples = 0;
  int periods = 0;
  SignalStats stats;               // of `samples` (FS)
  CrestLimitSummary limiter;       // iterations 0 for the sweep (not limited)
  Band band;                       // the band actually used
  // Profile in N^2/Hz or g^2/Hz: the profile's own RMS over the band (N or g).
  std::optional<double> profileRms;
};

// Validates `o` (spud::InputError naming the field) and generates the file for `seed`
// (file i of a set uses o.seed + i). Throws spud::InputError("crest_limit"/"rms"/...)
// when the result would break a safety rule that can only be checked once generated.
Excitation generateExcitation(const ExcitationOptions& o, std::uint64_t seed);

}  // namespace spud::acq
