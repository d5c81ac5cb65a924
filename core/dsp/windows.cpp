#include "core/dsp/windows.h"

#include <cmath>
#include <numbers>
#include <string>

#include "core/util/error.h"

namespace spud::dsp {

Eigen::VectorXd forceWindow(Eigen::Index n, Eigen::Index width, Eigen::Index taper) {
  if (width <= 0 || width > n || taper < 0)
    throw Error("force window: need 0 < width <= n and taper >= 0 (n = " + std::to_string(n) +
                ", width = " + std::to_string(width) + ", taper = " + std::to_string(taper) + ")");
  Eigen::VectorXd w = Eigen::VectorXd::Zero(n);
  w.head(width).setOnes();
  for (Eigen::Index i = 0; i < taper && width + i < n; ++i)
    w[width + i] = 0.5 * (1.0 + std::cos(std::numbers::pi * (i + 1) / (taper + 1)));
  return w;
}

ExponentialWindow exponentialWindow(Eigen::Index n, double fs, double endValue) {
  if (n < 2 || !(fs > 0) || !(endValue > 0 && endValue <= 1))
    throw Error("exponential window: need n >= 2, fs > 0 and 0 < endValue <= 1 (n = " + std::to_string(n) +
                ", fs = " + std::to_string(fs) + ", endValue = " + std::to_string(endValue) + ")");
  ExponentialWindow e;
  e.tau = endValue == 1.0 ? INFINITY : static_cast<double>(n - 1) / (fs * -std::log(endValue));
  e.w.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) e.w[i] = std::exp(-static_cast<double>(i) / (e.tau * fs));
  return e;
}

Eigen::VectorXd applyWindow(const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& w) {
  if (x.size() != w.size())
    throw Error("window of " + std::to_string(w.size()) + " samples applied to " + std::to_string(x.size()));
  return x.cwiseProduct(w);
}

}  // namespace spud::dsp
