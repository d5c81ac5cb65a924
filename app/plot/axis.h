#pragma once
// Axes of a 2-D plot: linear or logarithmic scales, their "nice" ticks and tick labels,
// and the map from data values to pixels.
#include <QString>
#include <optional>
#include <vector>

namespace spud::plot {

struct AxisSpec {
  QString label;                 // with the unit, e.g. "frequency (Hz)"
  bool log = false;              // base-10 logarithmic scale (non-positive data ignored)
  std::optional<double> min, max;  // fixed range; unset: from the data
};

struct Tick {
  double value = 0.0;
  QString label;       // empty for minor ticks
  bool major = true;
};

// Ticks of [lo, hi] on a linear scale with steps of 1, 2 or 5 x 10^k, at most about
// `maxTicks` major ticks. lo < hi.
std::vector<Tick> linearTicks(double lo, double hi, int maxTicks);
// Ticks of [lo, hi] (0 < lo < hi) on a log scale: decades labelled, 2..9 minor; when the
// range spans less than a decade, 1-2-5 ticks are labelled too.
std::vector<Tick> logTicks(double lo, double hi, int maxTicks);
// Short label of a tick value ("0.5", "200", "1e-06", "1e+05").
QString tickLabel(double v, double step = 0.0);

// Pads a data range into a plot range: empty or degenerate ranges become a unit span
// around the value; linear ranges get `pad` of their width on both ends; log ranges
// snap outward to 1-2-5 values.
std::pair<double, double> plotRange(double lo, double hi, bool log, double pad = 0.04);

// Maps data values on [lo, hi] to pixels on [p0, p1] (p1 < p0 for a y axis).
class AxisMap {
 public:
  AxisMap() = default;
  AxisMap(double lo, double hi, double p0, double p1, bool log);
  double operator()(double v) const;       // pixel of a value (log: v <= 0 maps below the axis)
  double inverse(double pixel) const;      // value at a pixel
  double lo() const { return lo_; }
  double hi() const { return hi_; }
  bool log() const { return log_; }

 private:
  double lo_ = 0, hi_ = 1, p0_ = 0, p1_ = 1;
  double tlo_ = 0, thi_ = 1;
  bool log_ = false;
};

}  // namespace spud::plot
