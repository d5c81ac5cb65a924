#include "acquisition/conditioning/condition.h"

#include <algorithm>
#include <cmath>

#include "core/util/error.h"

namespace spud::acq {

double dcOffset(const std::vector<double>& x, double startTime, double dt, const ConditioningOptions& o,
                const std::string& what) {
  if (o.dc == DcRemoval::None) return 0.0;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (o.dc == DcRemoval::PreTrigger && !(startTime + static_cast<double>(i) * dt < o.preTriggerEnd)) break;
    if (std::isfinite(x[i])) sum += x[i], ++n;
  }
  if (n == 0)
    throw InputError(what, o.dc == DcRemoval::PreTrigger
                               ? "no sample before t = " + std::to_string(o.preTriggerEnd) + " s for the pre-trigger DC offset"
                               : "no finite sample for the DC offset");
  return sum / static_cast<double>(n);
}

std::vector<double> advanceByDelay(const std::vector<double>& x, double dt, double delay) {
  if (delay == 0.0 || x.empty()) return x;
  std::vector<double> y(x.size());
  const double shift = delay / dt;
  const double last = static_cast<double>(x.size() - 1);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double s = std::clamp(static_cast<double>(i) + shift, 0.0, last);
    const std::size_t j = static_cast<std::size_t>(std::floor(s));
    const double w = s - static_cast<double>(j);
    y[i] = j + 1 < x.size() ? (1 - w) * x[j] + w * x[j + 1] : x[j];
  }
  return y;
}

}  // namespace spud::acq
