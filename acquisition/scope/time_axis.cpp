#include "acquisition/scope/time_axis.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace spud::acq::detail {
namespace {
std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}
}  // namespace

void analyseTimeColumn(ScopeRecord& rec, const std::function<std::size_t(std::size_t)>& lineOf,
                       double headerInterval, double tolerance, bool segmented) {
  const std::vector<double>& t = rec.time;
  const std::size_t n = t.size();
  rec.segmentStarts = {0};
  if (n == 0) return;
  rec.startTime = t[0];
  // Segments: the time restarts (LeCroy sequence mode). Elsewhere a backwards step is an
  // error of the time column, reported but kept.
  std::size_t backSteps = 0, firstBack = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (t[i] > t[i - 1]) continue;
    if (segmented && t[i] < t[i - 1]) {
      rec.segmentStarts.push_back(i);
    } else {
      if (backSteps++ == 0) firstBack = i;
    }
  }
  if (backSteps > 0) {
    rec.uniformTime = false;
    rec.warnings.push_back({lineOf(firstBack), "time does not increase (" + std::to_string(backSteps) +
                                                   " steps back or repeated); first at this line"});
  }
  // Interval from the longest segment: (last - first) / (count - 1).
  double dt = std::numeric_limits<double>::quiet_NaN();
  std::size_t longest = 0;
  for (std::size_t s = 0; s < rec.segmentStarts.size(); ++s) {
    const std::size_t a = rec.segmentStarts[s];
    const std::size_t b = s + 1 < rec.segmentStarts.size() ? rec.segmentStarts[s + 1] : n;
    if (b - a > longest && b - a >= 2) {
      longest = b - a;
      dt = (t[b - 1] - t[a]) / static_cast<double>(b - a - 1);
    }
  }
  if (std::isfinite(headerInterval) && headerInterval > 0) {
    if (!std::isfinite(dt) || std::abs(dt - headerInterval) <= tolerance * headerInterval) {
      dt = headerInterval;
    } else {
      rec.warnings.push_back({0, "the header's sample interval " + fmt(headerInterval) + " s disagrees with the time column (" +
                                     fmt(dt) + " s); the time column is used"});
    }
  }
  rec.sampleInterval = dt;
  if (!std::isfinite(dt) || dt <= 0) {
    rec.uniformTime = false;
    return;
  }
  double worst = 0;
  std::size_t worstAt = 0;
  for (std::size_t s = 0; s < rec.segmentStarts.size(); ++s) {
    const std::size_t a = rec.segmentStarts[s];
    const std::size_t b = s + 1 < rec.segmentStarts.size() ? rec.segmentStarts[s + 1] : n;
    for (std::size_t i = a; i < b; ++i) {
      const double d = std::abs(t[i] - (t[a] + static_cast<double>(i - a) * dt));
      if (d > worst) worst = d, worstAt = i;
    }
  }
  rec.maxTimeDeviation = worst;
  rec.maxTimeDeviationLine = lineOf(worstAt);
  if (worst > tolerance * dt) {
    rec.uniformTime = false;
    rec.warnings.push_back({rec.maxTimeDeviationLine, "time column is not uniform: largest deviation from a " + fmt(dt) +
                                                          " s grid is " + fmt(worst) + " s at this line"});
  }
  if (rec.uniformTime && rec.segmentStarts.size() == 1) rec.time.clear();
}

void resampleUniform(ScopeRecord& rec) {
  if (rec.time.size() < 2 || rec.segmentStarts.size() != 1 || !(rec.sampleInterval > 0)) return;
  const std::vector<double>& t = rec.time;
  // Sort-free: resampling assumes increasing time; a backwards step cannot be repaired.
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(t[i] > t[i - 1])) return;
  const double t0 = t.front(), dt = rec.sampleInterval;
  // The grid spans the column; an interval forced far below the column's spacing would
  // multiply the record (and a span that overflows has no grid at all).
  const double steps = std::floor((t.back() - t0) / dt + 1e-9);
  if (!(steps >= 0.0 && steps <= 4.0 * static_cast<double>(t.size()))) {
    rec.warnings.push_back({0, "not resampled: a " + fmt(dt) + " s grid over " + fmt(t.back() - t0) +
                                   " s would not have about one point per sample"});
    return;
  }
  const std::size_t m = static_cast<std::size_t>(steps) + 1;
  for (ScopeChannel& c : rec.channels) {
    std::vector<double> y(m);
    std::size_t j = 0;
    for (std::size_t i = 0; i < m; ++i) {
      const double ti = t0 + static_cast<double>(i) * dt;
      while (j + 2 < t.size() && t[j + 1] < ti) ++j;
      const double w = std::clamp((ti - t[j]) / (t[j + 1] - t[j]), 0.0, 1.0);
      y[i] = (1 - w) * c.values[j] + w * c.values[j + 1];
    }
    c.values.swap(y);
  }
  rec.warnings.push_back({0, "resampled onto a uniform " + fmt(dt) + " s grid by linear interpolation (" +
                                 std::to_string(t.size()) + " -> " + std::to_string(m) + " samples)"});
  rec.time.clear();
  rec.startTime = t0;
  rec.resampled = true;
  rec.uniformTime = true;
}

}  // namespace spud::acq::detail
