#include "core/dsp/filters.h"

#include <cmath>
#include <numbers>
#include <string>

#include "core/dsp/fft.h"
#include "core/util/error.h"

namespace spud::dsp {

double bandPassGain(double f, const BandPassOptions& o) {
  const double t = o.transitionHz;
  auto edge = [t](double d) {  // d = distance outside the band (Hz), > 0
    if (t <= 0 || d >= t) return 0.0;
    return 0.5 * (1.0 + std::cos(std::numbers::pi * d / t));
  };
  if (f < o.lowHz) return o.lowHz <= 0 ? 1.0 : edge(o.lowHz - f);
  if (f > o.highHz) return edge(f - o.highHz);
  return 1.0;
}

Eigen::VectorXd bandPassZeroPhase(const Eigen::Ref<const Eigen::VectorXd>& x, double fs, const BandPassOptions& o) {
  if (!(fs > 0) || o.lowHz < 0 || !(o.highHz > o.lowHz) || o.transitionHz < 0)
    throw Error("band-pass filter: need fs > 0 and 0 <= low < high (fs = " + std::to_string(fs) + " Hz, band " +
                std::to_string(o.lowHz) + "-" + std::to_string(o.highHz) + " Hz)");
  const Eigen::Index n = x.size();
  if (n < 2) return x;
  Eigen::VectorXd ext(2 * n);
  ext.head(n) = x;
  ext.tail(n) = x.reverse();
  Eigen::VectorXcd X = rfft(ext);
  const Eigen::Index N = ext.size();
  for (Eigen::Index k = 0; k < X.size(); ++k) X[k] *= bandPassGain(k * fs / static_cast<double>(N), o);
  return irfft(X, N).head(n);
}

}  // namespace spud::dsp
