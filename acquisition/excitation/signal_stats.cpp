#include "acquisition/excitation/signal_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/util/error.h"

namespace spud::acq {

double SignalStats::peakDb() const {
  return peak > 0.0 ? 20.0 * std::log10(peak) : -std::numeric_limits<double>::infinity();
}

SignalStats measureSignal(const Eigen::Ref<const Eigen::VectorXd>& x) {
  SignalStats s;
  const Eigen::Index n = x.size();
  Eigen::Index b = 0;
  while (b < n && x[b] == 0.0) ++b;
  Eigen::Index e = n;
  while (e > b && x[e - 1] == 0.0) --e;
  s.activeBegin = b;
  s.activeEnd = e;
  if (e == b) {
    s.activeBegin = s.activeEnd = 0;
    return s;
  }
  s.rms = std::sqrt(x.segment(b, e - b).squaredNorm() / static_cast<double>(e - b));
  s.peak = x.cwiseAbs().maxCoeff();
  s.crestFactor = s.peak / s.rms;
  return s;
}

double pcmFullScale(SampleFormat f) {
  switch (f) {
    case SampleFormat::Pcm16: return 32768.0;
    case SampleFormat::Pcm24: return 8388608.0;
    case SampleFormat::Float32: break;
  }
  throw Error("pcmFullScale: float samples have no integer code");
}

int pcmCode(double x, SampleFormat f) {
  const double fsCode = pcmFullScale(f);
  // The ceiling's own code, rounded down, so that rounding never lifts a peak above it.
  const double ceilingCode = std::floor(kPeakCeilingFs * fsCode);
  double c = std::nearbyint(x * fsCode);  // ties to even: the same on every IEEE machine
  c = std::clamp(c, -fsCode, fsCode - 1.0);
  c = std::clamp(c, -ceilingCode, ceilingCode);
  return static_cast<int>(c);
}

Eigen::VectorXd quantize(const Eigen::Ref<const Eigen::VectorXd>& x, SampleFormat f) {
  Eigen::VectorXd q(x.size());
  if (f == SampleFormat::Float32) {
    for (Eigen::Index i = 0; i < x.size(); ++i) q[i] = static_cast<double>(static_cast<float>(x[i]));
    return q;
  }
  const double fsCode = pcmFullScale(f);
  for (Eigen::Index i = 0; i < x.size(); ++i) q[i] = static_cast<double>(pcmCode(x[i], f)) / fsCode;
  return q;
}

void enforceCrestLimit(Eigen::VectorXd& q, double limit, SampleFormat f) {
  for (int pass = 0; pass < 20; ++pass) {
    const SignalStats s = measureSignal(q);
    if (s.crestFactor <= limit) return;
    const double level = limit * s.rms;
    // The largest stored value not above `level`.
    double stored = 0.0;
    if (f == SampleFormat::Float32) {
      float v = static_cast<float>(level);
      if (static_cast<double>(v) > level) v = std::nextafter(v, 0.0f);
      stored = v;
    } else {
      stored = std::floor(level * pcmFullScale(f)) / pcmFullScale(f);
    }
    for (Eigen::Index i = 0; i < q.size(); ++i)
      if (std::abs(q[i]) > level) q[i] = q[i] < 0.0 ? -stored : stored;
  }
  throw Error("crest limiter: the quantized drive does not settle under the crest-factor limit");
}

}  // namespace spud::acq
