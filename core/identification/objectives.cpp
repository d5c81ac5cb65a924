#include "core/identification/objectives.h"

#include <cmath>
#include <numbers>

#include "core/dsp/fft.h"
#include "core/dsp/parzen.h"
#include "core/dsp/welch.h"
#include "core/util/error.h"

namespace spud::ident {
namespace {

Eigen::Index nextPow2(Eigen::Index n) {
  Eigen::Index p = 1;
  while (p < n) p <<= 1;
  return p;
}

void checkOptions(const ObjectiveOptions& o, double fs, const std::string& where) {
  if (!(o.bandLowHz >= 0.0 && o.bandHighHz > o.bandLowHz))
    throw InputError(where + " band_hz", "expected 0 <= low < high");
  if (o.bandHighHz > fs / 2.0)
    throw InputError(where + " band_hz", "the band's top " + std::to_string(o.bandHighHz) + " Hz lies above the Nyquist frequency " +
                                             std::to_string(fs / 2.0) + " Hz of the records");
}

}  // namespace

void validateRecord(const SubstructureRecord& r, Eigen::Index samples, const std::string& where) {
  if (!(r.sampleRate > 0.0)) throw InputError(where, "the sample rate must be positive");
  if (r.interface.rows() != 3) throw InputError(where, "the interface needs acceleration_x, acceleration_y and the angular acceleration");
  if (r.internal.rows() < 1) throw InputError(where, "no internal response channel");
  const Eigen::Index n = r.interface.cols();
  if (r.internal.cols() != n || (r.force.size() && r.force.size() != n))
    throw InputError(where, "the channels have different lengths");
  if (n < samples)
    throw InputError(where, "the record has " + std::to_string(n) + " samples, fewer than the " + std::to_string(samples) +
                                " the identification uses (identification.samples)");
  if (!r.interface.allFinite() || !r.internal.allFinite()) throw InputError(where, "the record contains NaN or infinite samples");
}

TimeDomainObjective::TimeDomainObjective(const ReducedSubstructure& model, const SubstructureRecord& rec,
                                         const ObjectiveOptions& opt)
    : model_(model), opt_(opt) {
  validateRecord(rec, opt.samples, rec.label);
  checkOptions(opt, rec.sampleRate, rec.label);
  const double fs = rec.sampleRate;
  const Eigen::Index n = opt.samples;
  nfft_ = nextPow2(2 * n);  // zero padding >= the record: linear, not circular, convolution
  first_ = static_cast<Eigen::Index>(std::llround(opt.skipSeconds * fs));
  last_ = n - static_cast<Eigen::Index>(std::llround(opt.endTrimSeconds * fs));
  if (last_ - first_ < 16)
    throw InputError(rec.label, "skip_seconds leaves fewer than 16 samples to fit");
  const double df = fs / static_cast<double>(nfft_);
  kLo_ = static_cast<Eigen::Index>(std::ceil(opt.bandLowHz / df));
  kHi_ = static_cast<Eigen::Index>(std::floor(opt.bandHighHz / df));
  // The response is simulated on every line (DC excluded) so that it can be cut to the
  // record's length exactly like the measurement before both pass the same band filter:
  // filtering the uncut simulation instead leaves the filter's ringing at the record's end
  // in one signal only, which biased support_kr by ~1%.
  const Eigen::Index lines = nfft_ / 2;
  omega_ = Eigen::VectorXd::LinSpaced(lines, df, lines * df) * (2 * std::numbers::pi);
  inputSpectrum_.resize(3, omega_.size());
  for (int c = 0; c < 3; ++c) inputSpectrum_.row(c) = dsp::rfft(rec.interface.row(c).head(n).transpose(), nfft_).segment(1, lines).transpose();
  samples_ = n;
  measured_.resize(rec.internal.rows(), last_ - first_);
  scale_.resize(rec.internal.rows());
  for (Eigen::Index i = 0; i < rec.internal.rows(); ++i) {
    measured_.row(i) = bandFilter(rec.internal.row(i).head(n).transpose()).segment(first_, last_ - first_).transpose();
    const double ms = measured_.row(i).squaredNorm() / static_cast<double>(measured_.cols());
    if (!(ms > 0.0)) throw InputError(rec.label, "internal channel " + std::to_string(i) + " carries no signal in the band");
    scale_[i] = 1.0 / std::sqrt(ms);
  }
  if (measured_.rows() != model.outputCount())
    throw InputError(rec.label, "the record has " + std::to_string(measured_.rows()) + " internal channels, the model " +
                                    std::to_string(model.outputCount()));
}

Eigen::VectorXd TimeDomainObjective::bandFilter(const Eigen::VectorXd& x) const {
  // Zero-phase "filter window" of the study: zero padding, then every line outside the band removed.
  Eigen::VectorXcd X = dsp::rfft(x, nfft_);
  X.head(kLo_).setZero();
  X.tail(X.size() - kHi_ - 1).setZero();
  return dsp::irfft(X, nfft_).head(x.size());
}

Eigen::MatrixXd TimeDomainObjective::simulated(const SubstructureParameters& p) const {
  std::vector<Eigen::MatrixXcd> T;
  model_.transfer(p, omega_, T);
  Eigen::MatrixXd out(measured_.rows(), measured_.cols());
  Eigen::VectorXcd Y = Eigen::VectorXcd::Zero(nfft_ / 2 + 1);
  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    for (Eigen::Index k = 0; k < omega_.size(); ++k) Y[1 + k] = T[static_cast<size_t>(k)].row(i) * inputSpectrum_.col(k);
    const Eigen::VectorXd cut = dsp::irfft(Y, nfft_).head(samples_);
    out.row(i) = bandFilter(cut).segment(first_, last_ - first_).transpose();
  }
  return out;
}

Eigen::VectorXd TimeDomainObjective::residuals(const SubstructureParameters& p) const {
  const Eigen::MatrixXd sim = simulated(p);
  Eigen::MatrixXd r = (measured_ - sim);
  for (Eigen::Index i = 0; i < r.rows(); ++i) r.row(i) *= scale_[i];
  return Eigen::Map<const Eigen::VectorXd>(r.data(), r.size());
}

double TimeDomainObjective::fitness(const SubstructureParameters& p) const {
  return 1.0 / (opt_.c + residuals(p).squaredNorm());
}

FrequencyDomainObjective::FrequencyDomainObjective(const ReducedSubstructure& model, const SubstructureRecord& rec,
                                                   const ObjectiveOptions& opt)
    : model_(model), opt_(opt) {
  validateRecord(rec, opt.samples, rec.label);
  checkOptions(opt, rec.sampleRate, rec.label);
  const double fs = rec.sampleRate;
  const Eigen::Index first = static_cast<Eigen::Index>(std::llround(opt.skipSeconds * fs)), n = opt.samples;
  if (n - first < opt.segment)
    throw InputError(rec.label, "after skip_seconds the record holds " + std::to_string(n - first) +
                                    " samples, less than one spectral segment of " + std::to_string(opt.segment));
  if (opt.nfft < opt.segment) throw InputError(rec.label, "the FFT length must not be shorter than the segment");
  if (opt.instrumentalVariable && rec.force.size() == 0)
    throw InputError(rec.label, "the instrumental-variable fit needs the hull force channel, and this record has none");
  const bool iv = opt.instrumentalVariable;
  const Eigen::Index no = rec.internal.rows(), nc = 3 + no + (iv ? 1 : 0);
  const double df = fs / static_cast<double>(opt.nfft);
  const Eigen::Index kLo = static_cast<Eigen::Index>(std::ceil(opt.bandLowHz / df)),
                     kHi = static_cast<Eigen::Index>(std::floor(opt.bandHighHz / df));
  const Eigen::Index p = opt.parzenLines, a = std::max<Eigen::Index>(0, kLo - p), b = std::min<Eigen::Index>(opt.nfft / 2, kHi + p);
  // Hann-windowed segments with 50% overlap, zero-padded: S = E[X X^H] on lines a..b.
  const Eigen::VectorXd w = dsp::makeWindow(dsp::Window::Hann, opt.segment);
  std::vector<Eigen::MatrixXcd> S(static_cast<size_t>(b - a + 1), Eigen::MatrixXcd::Zero(nc, nc));
  int segments = 0;
  Eigen::MatrixXcd X(b - a + 1, nc);
  for (Eigen::Index s = first; s + opt.segment <= n; s += opt.segment / 2, ++segments) {
    for (Eigen::Index c = 0; c < nc; ++c) {
      const Eigen::VectorXd x = c < 3 ? Eigen::VectorXd(rec.interface.row(c).segment(s, opt.segment).transpose())
                                : c < 3 + no ? Eigen::VectorXd(rec.internal.row(c - 3).segment(s, opt.segment).transpose())
                                             : Eigen::VectorXd(rec.force.segment(s, opt.segment));
      X.col(c) = dsp::rfft(x.cwiseProduct(w), opt.nfft).segment(a, b - a + 1);
    }
    for (Eigen::Index k = 0; k <= b - a; ++k) S[static_cast<size_t>(k)] += X.row(k).transpose() * X.row(k).conjugate();
  }
  const double scale = 2.0 / (fs * w.squaredNorm() * segments);
  // Parzen smoothing of every entry along frequency (thesis Appendix B).
  for (Eigen::Index i = 0; i < nc; ++i)
    for (Eigen::Index j = 0; j < nc; ++j) {
      Eigen::VectorXcd line(b - a + 1);
      for (Eigen::Index k = 0; k <= b - a; ++k) line[k] = S[static_cast<size_t>(k)](i, j);
      if (p > 0) line = dsp::parzenSmooth(line, static_cast<int>(p));
      for (Eigen::Index k = 0; k <= b - a; ++k) S[static_cast<size_t>(k)](i, j) = line[k] * scale;
    }
  for (Eigen::Index k = kLo; k <= kHi; ++k) {
    const Eigen::MatrixXcd& m = S[static_cast<size_t>(k - a)];
    Saa_.push_back(m.topLeftCorner(3, 3));
    Syy_.push_back(m.block(3, 3, no, no));
    if (iv) {
      Saf_.push_back(m.block(0, nc - 1, 3, 1));
      Syf_.push_back(m.block(3, nc - 1, no, 1));
    }
  }
  freqHz_ = Eigen::VectorXd::LinSpaced(kHi - kLo + 1, kLo * df, kHi * df);
  omega_ = freqHz_ * (2 * std::numbers::pi);
  Eigen::VectorXd ms(no);
  for (Eigen::Index i = 0; i < no; ++i) ms[i] = rec.internal.row(i).segment(first, n - first).squaredNorm() / static_cast<double>(n - first);
  weight_ = (ms * ms.transpose()).cwiseSqrt().cwiseInverse();
  if (iv) {
    const double mf = rec.force.segment(first, n - first).squaredNorm() / static_cast<double>(n - first);
    ivWeight_ = (ms * mf).cwiseSqrt().cwiseInverse();
  }
  if (no != model.outputCount())
    throw InputError(rec.label, "the record has " + std::to_string(no) + " internal channels, the model " + std::to_string(model.outputCount()));
}

Eigen::VectorXd FrequencyDomainObjective::residuals(const SubstructureParameters& p) const {
  std::vector<Eigen::MatrixXcd> T;
  model_.transfer(p, omega_, T);
  const Eigen::Index no = weight_.rows(), pairs = no * (no + 1) / 2;
  if (!Saf_.empty()) {  // instrumental variable: S_yf = T S_af
    Eigen::VectorXd r(static_cast<Eigen::Index>(T.size()) * no);
    for (size_t k = 0; k < T.size(); ++k)
      r.segment(static_cast<Eigen::Index>(k) * no, no) = (Syf_[k] - T[k] * Saf_[k]).cwiseAbs().cwiseProduct(ivWeight_);
    return r;
  }
  Eigen::VectorXd r(static_cast<Eigen::Index>(T.size()) * pairs);
  Eigen::Index idx = 0;
  for (size_t k = 0; k < T.size(); ++k) {
    const Eigen::MatrixXcd sim = T[k] * Saa_[k] * T[k].adjoint();
    for (Eigen::Index j = 0; j < no; ++j)
      for (Eigen::Index l = j; l < no; ++l) r[idx++] = std::abs(Syy_[k](j, l) - sim(j, l)) * weight_(j, l);
  }
  return r;
}

double FrequencyDomainObjective::fitness(const SubstructureParameters& p) const { return 1.0 / (opt_.c + residuals(p).sum()); }

Eigen::MatrixXd FrequencyDomainObjective::measuredPsd() const {
  Eigen::MatrixXd out(weight_.rows(), static_cast<Eigen::Index>(Syy_.size()));
  for (size_t k = 0; k < Syy_.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = Syy_[k].diagonal().real();
  return out;
}

Eigen::MatrixXd FrequencyDomainObjective::simulatedPsd(const SubstructureParameters& p) const {
  std::vector<Eigen::MatrixXcd> T;
  model_.transfer(p, omega_, T);
  Eigen::MatrixXd out(weight_.rows(), static_cast<Eigen::Index>(T.size()));
  for (size_t k = 0; k < T.size(); ++k) out.col(static_cast<Eigen::Index>(k)) = (T[k] * Saa_[k] * T[k].adjoint()).diagonal().real();
  return out;
}

}  // namespace spud::ident
