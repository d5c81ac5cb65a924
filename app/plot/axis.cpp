#include "app/plot/axis.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spud::plot {

namespace {

double niceStep(double span, int maxTicks) {
  const double raw = span / std::max(1, maxTicks);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) return m * mag;
  return 10.0 * mag;
}

}  // namespace

QString tickLabel(double v, double step) {
  if (v == 0.0 || (step > 0 && std::abs(v) < step * 1e-9)) return QStringLiteral("0");
  const double a = std::abs(v);
  if (a >= 1e-3 && a < 1e5) {
    // Enough decimals for the step (a step of 0.05 needs two).
    int decimals = 0;
    if (step > 0 && step < 1) decimals = std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    else if (step == 0 && a < 1) decimals = std::min(6, static_cast<int>(std::ceil(-std::log10(a))) + 1);
    QString s = QString::number(v, 'f', decimals);
    if (s.contains('.')) {
      while (s.endsWith('0')) s.chop(1);
      if (s.endsWith('.')) s.chop(1);
    }
    return s;
  }
  return QString::number(v, 'g', 3);
}

std::vector<Tick> linearTicks(double lo, double hi, int maxTicks) {
  std::vector<Tick> t;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return t;
  const double step = niceStep(hi - lo, maxTicks);
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int k = 0; k < 1000; ++k) {
    const double v = first + k * step;
    if (v > hi + step * 1e-9) break;
    t.push_back({std::abs(v) < step * 1e-9 ? 0.0 : v, tickLabel(v, step), true});
  }
  return t;
}

std::vector<Tick> logTicks(double lo, double hi, int maxTicks) {
  std::vector<Tick> t;
  if (!(lo > 0) || !(hi > lo) || !std::isfinite(hi)) return t;
  const int d0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
  const int d1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
  const int decades = d1 - d0;
  // Label every n-th decade so that at most maxTicks labels appear.
  const int every = std::max(1, (decades + maxTicks - 1) / std::max(1, maxTicks));
  const bool labelMinors = decades <= 1;
  for (int d = d0; d <= d1; ++d) {
    const double base = std::pow(10.0, d);
    for (int m = 1; m <= 9; ++m) {
      const double v = m * base;
      if (v < lo * (1 - 1e-9) || v > hi * (1 + 1e-9)) continue;
      if (m == 1) {
        const bool labelled = (d - d0) % every == 0;
        t.push_back({v, labelled ? tickLabel(v) : QString(), labelled});
      } else if (decades <= 6) {
        const bool lab = labelMinors && (m == 2 || m == 5);
        t.push_back({v, lab ? tickLabel(v) : QString(), false});
      }
    }
  }
  return t;
}

std::pair<double, double> plotRange(double lo, double hi, bool log, double pad) {
  if (log) {
    if (!(hi > 0) || !std::isfinite(hi)) return {1.0, 10.0};
    if (!(lo > 0) || !std::isfinite(lo)) lo = hi * 1e-3;
    if (hi <= lo * (1 + 1e-12)) {
      lo /= 2;
      hi *= 2;
    }
    auto snapDown = [](double v) {
      const double b = std::pow(10.0, std::floor(std::log10(v)));
      for (double m : {5.0, 2.0, 1.0})
        if (m * b <= v * (1 + 1e-12)) return m * b;
      return b;
    };
    auto snapUp = [](double v) {
      const double b = std::pow(10.0, std::floor(std::log10(v)));
      for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * b >= v * (1 - 1e-12)) return m * b;
      return 10 * b;
    };
    return {snapDown(lo), snapUp(hi)};
  }
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0.0, 1.0};
  if (hi - lo <= std::abs(hi) * 1e-12 + std::numeric_limits<double>::min()) {
    const double c = lo, w = std::abs(c) > 0 ? std::abs(c) * 0.1 : 1.0;
    return {c - w, c + w};
  }
  const double w = hi - lo;
  return {lo - pad * w, hi + pad * w};
}

AxisMap::AxisMap(double lo, double hi, double p0, double p1, bool log)
    : lo_(lo), hi_(hi), p0_(p0), p1_(p1), log_(log) {
  tlo_ = log ? std::log10(lo) : lo;
  thi_ = log ? std::log10(hi) : hi;
  if (thi_ == tlo_) thi_ = tlo_ + 1;
}

double AxisMap::operator()(double v) const {
  double t;
  if (log_) t = v > 0 ? std::log10(v) : tlo_ - 10 * (thi_ - tlo_);
  else t = v;
  return p0_ + (t - tlo_) / (thi_ - tlo_) * (p1_ - p0_);
}

double AxisMap::inverse(double pixel) const {
  const double t = tlo_ + (pixel - p0_) / (p1_ - p0_) * (thi_ - tlo_);
  return log_ ? std::pow(10.0, t) : t;
}

}  // namespace spud::plot
