#pragma once
// Level statistics of a drive signal and its quantization to a WAV sample format. The
// generator (for the sidecar) and the read-back report use the same definitions, so the
// two agree to the last digit on the same file.
#include <Eigen/Core>

#include "acquisition/excitation/excitation_options.h"

namespace spud::acq {

// Statistics over the active span: from the first to the last non-zero sample, so that
// the appended zeros (tail, burst off-time) and the fades' exact-zero end points do not
// dilute the RMS. Levels in the signal's own unit (FS for WAV samples).
struct SignalStats {
  Eigen::Index activeBegin = 0;  // first non-zero sample
  Eigen::Index activeEnd = 0;    // one past the last non-zero sample (0 when all zero)
  double rms = 0.0;
  double peak = 0.0;             // max |x| over the whole signal
  double crestFactor = 0.0;      // peak / rms (0 when all zero)
  double peakDb() const;         // 20 log10(peak), e.g. dBFS; -inf when all zero
};
SignalStats measureSignal(const Eigen::Ref<const Eigen::VectorXd>& x);

// Rounds FS samples to what the format stores and returns them as FS again: PCM codes
// round(x * 2^(B-1)) clamped to the code range and to the -1 dBFS ceiling's code (only a
// sample within half a step of the ceiling can need that), or IEEE single precision.
Eigen::VectorXd quantize(const Eigen::Ref<const Eigen::VectorXd>& x, SampleFormat f);

// Lowers the few quantized samples whose |x| exceeds limit x RMS to the largest value the
// format holds below that level, repeating until the crest factor is <= limit. Rounding
// to the format can lift a crest factor that met the limit by a fraction of a step; this
// takes it back down by changing samples by at most one step.
void enforceCrestLimit(Eigen::VectorXd& quantized, double limit, SampleFormat f);

// Integer code of one FS sample for PCM formats (as quantize() rounds it).
int pcmCode(double x, SampleFormat f);
// 2^(B-1): the code of 1.0 FS (libsndfile's normalisation) for PCM formats.
double pcmFullScale(SampleFormat f);

}  // namespace spud::acq
