#include "core/dsp/segment.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/util/error.h"

namespace spud::dsp {

ForcingWindow findForcingWindow(const Eigen::Ref<const Eigen::VectorXd>& f, const ForcingWindowOptions& o,
                                const std::string& what) {
  if (o.samples <= 0 || o.thresholdFraction <= 0 || o.thresholdFraction >= 1 || o.preTrigger < 0)
    throw Error("forcing window: need samples > 0, 0 < thresholdFraction < 1, preTrigger >= 0");
  const Eigen::Index n = f.size();
  const double base = o.baselineSamples > 0 ? f.head(std::min(o.baselineSamples, n)).mean() : 0.0;
  double peak = 0.0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (std::isfinite(f[i])) peak = std::max(peak, std::abs(f[i] - base));
  if (!(peak > 0)) throw InputError(what, "the force is zero throughout; no forcing window");
  Eigen::Index onset = -1;
  for (Eigen::Index i = 0; i < n; ++i)
    if (std::abs(f[i] - base) > o.thresholdFraction * peak) {
      onset = i;
      break;
    }
  ForcingWindow w;
  w.onset = onset;
  w.start = std::max<Eigen::Index>(0, onset - o.preTrigger);
  w.samples = o.samples;
  if (w.start + w.samples > n)
    throw InputError(what, "the forcing window starting at sample " + std::to_string(w.start) + " needs " +
                               std::to_string(o.samples) + " samples but the record has only " +
                               std::to_string(n - w.start) + " from there");
  return w;
}

Eigen::VectorXd extract(const Eigen::Ref<const Eigen::VectorXd>& x, const ForcingWindow& w) {
  if (w.start < 0 || w.start + w.samples > x.size())
    throw Error("forcing window [" + std::to_string(w.start) + ", " + std::to_string(w.start + w.samples) +
                ") outside a record of " + std::to_string(x.size()) + " samples");
  return x.segment(w.start, w.samples);
}

}  // namespace spud::dsp
