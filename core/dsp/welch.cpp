#include "core/dsp/welch.h"

#include <numbers>
#include <string>

#include "core/dsp/fft.h"
#include "core/util/error.h"

namespace spud::dsp {

Eigen::VectorXd makeWindow(Window w, Eigen::Index n) {
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i)
    v[i] = (w == Window::Hann) ? 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n))
                               : 1.0;
  return v;
}

CrossSpectrum welchCsd(const Eigen::Ref<const Eigen::MatrixXd>& x, const WelchOptions& opt) {
  const Eigen::Index n = x.rows(), nch = x.cols(), seg = opt.segment;
  const Eigen::Index overlap = opt.overlap < 0 ? seg / 2 : opt.overlap;
  if (seg < 2 || overlap >= seg) throw Error("Welch: segment must be >= 2 samples and overlap < segment");
  if (n < seg) throw Error("Welch: signal of " + std::to_string(n) + " samples is shorter than one segment (" +
                           std::to_string(seg) + ")");
  if (!(opt.sampleRate > 0.0)) throw Error("Welch: sample rate must be positive");
  const Eigen::VectorXd w = makeWindow(opt.window, seg);
  const double scale = 1.0 / (opt.sampleRate * w.squaredNorm());
  const Eigen::Index step = seg - overlap, lines = seg / 2 + 1;

  CrossSpectrum out;
  out.frequency = rfftFrequencies(seg, opt.sampleRate);
  out.S.assign(static_cast<size_t>(lines), Eigen::MatrixXcd::Zero(nch, nch));
  Eigen::MatrixXcd X(lines, nch);
  for (Eigen::Index start = 0; start + seg <= n; start += step) {
    for (Eigen::Index c = 0; c < nch; ++c) {
      Eigen::VectorXd s = x.col(c).segment(start, seg);
      if (opt.removeMean) s.array() -= s.mean();
      X.col(c) = rfft(s.cwiseProduct(w));
    }
    for (Eigen::Index k = 0; k < lines; ++k) out.S[k] += X.row(k).transpose() * X.row(k).conjugate();
    ++out.segments;
  }
  for (Eigen::Index k = 0; k < lines; ++k) {
    const bool edge = (k == 0) || (seg % 2 == 0 && k == lines - 1);
    out.S[k] *= (edge ? 1.0 : 2.0) * scale / out.segments;
  }
  return out;
}

Psd welchPsd(const Eigen::Ref<const Eigen::VectorXd>& x, const WelchOptions& opt) {
  const CrossSpectrum c = welchCsd(x, opt);
  Psd p;
  p.frequency = c.frequency;
  p.segments = c.segments;
  p.psd.resize(c.frequency.size());
  for (Eigen::Index k = 0; k < p.psd.size(); ++k) p.psd[k] = c.S[k](0, 0).real();
  return p;
}

}  // namespace spud::dsp
