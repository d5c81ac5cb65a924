#include "core/dsp/quantisation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/dsp/welch.h"

namespace spud::dsp {

double quantisationStep(const Eigen::Ref<const Eigen::VectorXd>& x) {
  std::vector<double> v(x.data(), x.data() + x.size());
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  if (v.size() < 3 || v.size() > 65536) return 0.0;
  double q = std::numeric_limits<double>::infinity();
  const double span = v.back() - v.front();
  for (size_t i = 1; i < v.size(); ++i)
    if (v[i] - v[i - 1] > 1e-12 * span) q = std::min(q, v[i] - v[i - 1]);
  if (!std::isfinite(q)) return 0.0;
  // On a grid every spacing is a whole multiple of q (up to the CSV's printed digits).
  size_t off = 0;
  for (size_t i = 1; i < v.size(); ++i) {
    const double m = (v[i] - v[i - 1]) / q;
    off += std::abs(m - std::round(m)) > 0.02;
  }
  return off <= v.size() / 100 ? q : 0.0;
}

double snrAboveQuantisationDb(const Eigen::Ref<const Eigen::VectorXd>& x, double sampleRate, double step, double lowHz,
                              double highHz, Eigen::Index segment) {
  if (!(step > 0.0) || x.size() < segment) return std::numeric_limits<double>::quiet_NaN();
  WelchOptions o;
  o.sampleRate = sampleRate;
  o.segment = segment;
  const Psd p = welchPsd(x, o);
  double sum = 0.0;
  int lines = 0;
  for (Eigen::Index k = 0; k < p.frequency.size(); ++k)
    if (p.frequency[k] >= lowHz && p.frequency[k] <= highHz) sum += p.psd[k], ++lines;
  if (lines == 0) return std::numeric_limits<double>::quiet_NaN();
  const double floor = step * step / (6.0 * sampleRate);
  return 10.0 * std::log10(sum / lines / floor);
}

}  // namespace spud::dsp
