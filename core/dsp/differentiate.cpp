#include "core/dsp/differentiate.h"

#include <algorithm>
#include <complex>
#include <numbers>
#include <string>

#include "core/dsp/fft.h"
#include "core/util/error.h"

namespace spud::dsp {

Eigen::VectorXd spectralDerivative(const Eigen::Ref<const Eigen::VectorXd>& x, double fs, double maxHz) {
  if (!(fs > 0)) throw Error("differentiation needs fs > 0, got " + std::to_string(fs));
  const Eigen::Index n = x.size();
  if (n < 3) throw Error("spectral derivative needs at least 3 samples, got " + std::to_string(n));
  const double slope = (x[n - 1] - x[0]) * fs / static_cast<double>(n - 1);
  Eigen::VectorXd r(n);
  for (Eigen::Index i = 0; i < n; ++i) r[i] = x[i] - x[0] - slope * static_cast<double>(i) / fs;
  // Odd extension of period 2(n-1): r[0..n-1], -r[n-2..1].
  const Eigen::Index N = 2 * (n - 1);
  Eigen::VectorXd ext(N);
  ext.head(n) = r;
  for (Eigen::Index i = 1; i < n - 1; ++i) ext[n - 1 + i] = -r[n - 1 - i];
  Eigen::VectorXcd X = rfft(ext);
  const std::complex<double> I(0.0, 1.0);
  for (Eigen::Index k = 0; k < X.size(); ++k) {
    const double f = k * fs / static_cast<double>(N);
    const bool drop = (k == N / 2) || (maxHz > 0 && f > maxHz);  // Nyquist line has no sign
    X[k] = drop ? 0.0 : X[k] * I * (2.0 * std::numbers::pi * f);
  }
  Eigen::VectorXd d = irfft(X, N).head(n);
  d.array() += slope;
  return d;
}

Eigen::VectorXd smoothingDerivative(const Eigen::Ref<const Eigen::VectorXd>& x, double fs, int m) {
  if (!(fs > 0) || m < 1) throw Error("smoothing derivative needs fs > 0 and m >= 1 (m = " + std::to_string(m) + ")");
  const Eigen::Index n = x.size();
  if (n < 3) throw Error("smoothing derivative needs at least 3 samples, got " + std::to_string(n));
  Eigen::VectorXd d(n);
  d[0] = (-3.0 * x[0] + 4.0 * x[1] - x[2]) * fs / 2.0;
  d[n - 1] = (3.0 * x[n - 1] - 4.0 * x[n - 2] + x[n - 3]) * fs / 2.0;
  for (Eigen::Index i = 1; i + 1 < n; ++i) {
    const Eigen::Index h = std::min<Eigen::Index>({m, i, n - 1 - i});
    double num = 0.0, den = 0.0;
    for (Eigen::Index j = 1; j <= h; ++j) {
      num += static_cast<double>(j) * (x[i + j] - x[i - j]);
      den += 2.0 * static_cast<double>(j * j);
    }
    d[i] = num / den * fs;
  }
  return d;
}

}  // namespace spud::dsp
