#include "core/dsp/parzen.h"

#include <cmath>
#include <string>

#include "core/util/error.h"

namespace spud::dsp {

Eigen::VectorXd parzenWeights(int p) {
  if (p < 1) throw Error("Parzen smoothing needs p >= 1 lines, got " + std::to_string(p));
  Eigen::VectorXd w(2 * p + 1);
  for (int j = -p; j <= p; ++j) {
    const double r = std::abs(j) / static_cast<double>(p);
    w[j + p] = 2 * std::abs(j) <= p ? 1.0 - 6.0 * r * r + 6.0 * r * r * r : 2.0 * std::pow(1.0 - r, 3);
  }
  return w;
}

namespace {
template <class V>
V smooth(const V& s, int p) {
  const Eigen::VectorXd w = parzenWeights(p);
  const Eigen::Index n = s.size();
  V out(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    typename V::Scalar acc = 0;
    double wsum = 0;
    for (int j = -p; j <= p; ++j) {
      const Eigen::Index i = k + j;
      if (i < 0 || i >= n) continue;
      acc += w[j + p] * s[i];
      wsum += w[j + p];
    }
    out[k] = acc / wsum;
  }
  return out;
}
}  // namespace

Eigen::VectorXd parzenSmooth(const Eigen::Ref<const Eigen::VectorXd>& s, int p) { return smooth(Eigen::VectorXd(s), p); }
Eigen::VectorXcd parzenSmooth(const Eigen::Ref<const Eigen::VectorXcd>& s, int p) { return smooth(Eigen::VectorXcd(s), p); }

}  // namespace spud::dsp
