#pragma once
// From the simulated physical signal at the internal step to what the oscilloscope
// writes: sensor dynamics (first-order high/low-pass), the scope's anti-alias filter and
// decimation (with an optional channel delay, fractional samples included), then volts
// through the sensitivity, additive white noise as a percentage of the clean RMS, a DC
// offset, and 8-bit quantisation on a per-channel vertical scale chosen so that the signal
// spans a random 60-80% (case setting) of the screen.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/util/rng.h"
#include "tools/virtual_lab/vlab_case.h"

namespace spud::vlab {

// First-order high-pass (highpass = true) or low-pass at fc (Hz), bilinear transform with
// the corner prewarped, applied in place to samples at step h (s). fc <= 0: no filter.
void firstOrderFilter(Eigen::VectorXd& x, double h, double fcHz, bool highpass);

// Anti-alias filter and decimation: sample k of the result is the low-passed fine signal
// (Blackman-windowed sinc, cut-off 0.42 fs, half-width 24 output samples, unit DC gain)
// at time t0 + k T - delay, where the fine signal x_j is at j h (zero before j = 0 and
// held after the end). Output rate 1/T; `points` samples.
Eigen::VectorXd decimate(const Eigen::VectorXd& x, double h, double t0, double T, int points, double delay = 0.0);

// What the scope did to one channel (kept in truth.json).
struct ScreenSettings {
  double voltsPerDiv = 0.0;  // V/div (8 divisions on screen)
  double position = 0.0;     // V at the screen centre
  double lsb = 0.0;          // V per ADC code (25 codes per division, 256 codes in all)
  double dcOffset = 0.0;     // V added by the sensor/amplifier
  double noiseRms = 0.0;     // V of additive noise
  double cleanRms = 0.0;     // V of the clean signal
  std::size_t clipped = 0;   // samples clipped at the ADC rails
  nlohmann::json toJson() const;
};

// Volts of the clean signal (SI * voltsPerSi) through noise, offset and quantisation.
Eigen::VectorXd measureVolts(const Eigen::VectorXd& cleanVolts, double noisePercent, const ScopeSettings& scope, Rng& rng,
                             ScreenSettings& screen);

}  // namespace spud::vlab
