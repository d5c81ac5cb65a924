#include "core/identification/objectives.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "core/dsp/fft.h"
#include "core/dsp/parzen.h"
#include "core/dsp/welch.h"
#include "core/util/error.h"

// "These loop iterations are independent" (GCC's ivdep), for loops over many arrays whose
// runtime alias checks GCC's vectoriser gives up on. Clang does its own checks (and its
// assume_safety hint only warns in the instrumented fuzz build), so it gets none.
#if defined(__clang__)
#define SPUD_IVDEP
#else
#define SPUD_IVDEP _Pragma("GCC ivdep")
#endif

namespace spud::ident {
namespace {

void checkOptions(const ObjectiveOptions& o, double fs, const std::string& where) {
  if (!(o.bandLowHz >= 0.0 && o.bandHighHz > o.bandLowHz))
    throw InputError(where + " band_hz", "expected 0 <= low < high");
  if (o.bandHighHz > fs / 2.0)
    throw InputError(where + " band_hz", "the band's top " + std::to_string(o.bandHighHz) + " Hz lies above the Nyquist frequency " +
                                             std::to_string(fs / 2.0) + " Hz of the records");
}

// Per line (row of `s`, entries r * 3 + c of a 3 x 3 positive semidefinite Hermitian S):
// the lower-triangular L with S = L L^H, columns as FrequencyDomainObjective::saaFactor_.
// A pivot at rounding level (a channel without signal on that line, or one that is a
// combination of the others) gives a zero column: its Schur complement is zero up to
// rounding, so L L^H still equals S to rounding.
Eigen::MatrixXd hermitianFactor3(const Eigen::MatrixXcd& s) {
  using C = std::complex<double>;
  Eigen::MatrixXd f(s.rows(), 9);
  for (Eigen::Index k = 0; k < s.rows(); ++k) {
    const double tiny = 1e-14 * (s(k, 0).real() + s(k, 4).real() + s(k, 8).real());
    auto root = [&](double pivot) { return pivot > tiny ? std::sqrt(pivot) : 0.0; };
    auto over = [](C a, double d) { return d > 0.0 ? a / d : C(0.0); };
    const double l00 = root(s(k, 0).real());
    const C l10 = over(s(k, 3), l00), l20 = over(s(k, 6), l00);
    const double l11 = root(s(k, 4).real() - std::norm(l10));
    const C l21 = over(s(k, 7) - l20 * std::conj(l10), l11);
    const double l22 = root(s(k, 8).real() - std::norm(l20) - std::norm(l21));
    f.row(k) << l00, l10.real(), l10.imag(), l20.real(), l20.imag(), l11, l21.real(), l21.imag(), l22;
  }
  return f;
}

// A record's noise PSD on the band lines kLo..kLo+L-1 (lines x channels, interface 3 then
// internal): per line the largest of the quantisation floor, the known white noise and the quiet window's Welch PSD
// (Hann segments `w` with 50% overlap, zero-padded to nfft, averaged over +-half the
// smoothing width). The tail measures the whole floor when the noise dithers the quantiser;
// a noise well below one step leaves the quantiser on one code there, and the tail reads
// less than the rounding error of the busy signal during the drive, which the step gives.
Eigen::MatrixXd noiseFloor(const SubstructureRecord& r, const ObjectiveOptions& opt, const Eigen::VectorXd& w, Eigen::Index nfft,
                           Eigen::Index kLo, Eigen::Index L) {
  const double fs = r.sampleRate, df = fs / static_cast<double>(nfft);
  const Eigen::Index channels = 3 + r.internal.rows();
  Eigen::MatrixXd N = Eigen::MatrixXd::Zero(L, channels);
  if (r.quantisationStep.size() == channels)
    for (Eigen::Index c = 0; c < channels; ++c) {
      const double level = r.quantisationStep[c] * r.quantisationStep[c] / (6.0 * fs);
      for (Eigen::Index k = 0; k < L; ++k) {
        const double omega = 2 * std::numbers::pi * df * static_cast<double>(kLo + k);
        N(k, c) = (c == 2 && r.gyroDifferentiated) ? level * omega * omega : level;
      }
    }
  if (r.whiteNoiseRms.size() == channels)  // one-sided PSD of white noise: 2 sigma^2 / fs
    for (Eigen::Index c = 0; c < channels; ++c)
      N.col(c) = N.col(c).cwiseMax(2.0 * r.whiteNoiseRms[c] * r.whiteNoiseRms[c] / fs);
  if (!opt.hasNoiseWindow()) return N;
  const Eigen::Index nb = static_cast<Eigen::Index>(std::llround(opt.noiseBeginSeconds * fs)),
                     ne = std::min<Eigen::Index>(static_cast<Eigen::Index>(std::llround(opt.noiseEndSeconds * fs)), r.interface.cols());
  const Eigen::Index seg = w.size();
  if (ne - nb < seg)
    throw InputError(r.label + " noise window", "the record holds " + std::to_string(std::max<Eigen::Index>(0, ne - nb)) +
                                                    " samples in it, fewer than one spectral segment of " + std::to_string(seg) +
                                                    " (identification.noise_window_s)");
  const Eigen::Index half = static_cast<Eigen::Index>(std::llround(opt.noiseSmoothingHz / 2.0 / df));
  for (Eigen::Index c = 0; c < channels; ++c) {
    const Eigen::VectorXd x = channelRow(r, c).segment(nb, ne - nb).transpose();
    Eigen::VectorXd cumulative = Eigen::VectorXd::Zero(nfft / 2 + 2);  // running sum of the PSD over lines
    int segments = 0;
    for (Eigen::Index s = 0; s + seg <= x.size(); s += seg / 2, ++segments) {
      const Eigen::VectorXd p = dsp::rfft(x.segment(s, seg).cwiseProduct(w), nfft).cwiseAbs2();
      for (Eigen::Index k = 0; k < p.size(); ++k) cumulative[k + 1] += p[k];
    }
    for (Eigen::Index k = 1; k < cumulative.size(); ++k) cumulative[k] += cumulative[k - 1];
    const double scale = 2.0 / (fs * w.squaredNorm() * segments);
    for (Eigen::Index k = 0; k < L; ++k) {
      const Eigen::Index lo = std::max<Eigen::Index>(1, kLo + k - half), hi = std::min<Eigen::Index>(nfft / 2, kLo + k + half);
      N(k, c) = std::max(N(k, c), scale * (cumulative[hi + 1] - cumulative[lo]) / static_cast<double>(hi - lo + 1));
    }
  }
  return N;
}

// Whether noise floors N (lines x channels: interface 3, then `outputs`) let both domains
// weight by the residual's noise: a floor on every output line keeps the residual's noise
// PSD v > 0, and without any on the interface there is no input noise to weigh.
bool floorsAllowTheNoiseWeight(const Eigen::MatrixXd& N, Eigen::Index outputs) {
  return (N.rightCols(outputs).array() > 0.0).all() && (N.leftCols(3).array() > 0.0).any();
}

// Y_k = sum_c T_c(w_k) X_c(w_k) on n lines, written interleaved (re, im) into the FFT
// workspace. T's three columns of one output lie `stride` apart, X's three `n` apart.
__attribute__((target_clones("arch=x86-64-v3", "default")))
void outputSpectrum(const double* tr, const double* ti, Eigen::Index stride, const double* xr, const double* xi, double* y,
                    Eigen::Index n) {
  SPUD_IVDEP
  for (Eigen::Index k = 0; k < n; ++k) {
    double yr = 0.0, yi = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double a = tr[c * stride + k], b = ti[c * stride + k], u = xr[c * n + k], v = xi[c * n + k];
      yr += a * u - b * v;
      yi += a * v + b * u;
    }
    y[2 * k] = yr;
    y[2 * k + 1] = yi;
  }
}

// The residual spectra er, ei (real and imaginary parts, L lines x no outputs, column
// major) on each line times G^-1, where G G^H = C = diag(N_y) + T diag(N_a) T^H (Cholesky,
// lower) is the covariance that noise alone leaves there. T's entry (output j, channel c)
// lies at tr/ti + (j * 3 + c) * stride, N_a (L x 3) and N_y (L x no) are column major; g
// holds the packed lower triangle of G (L x no(no+1)/2 each part). Each step runs over all
// lines at once (they are independent), in real arithmetic, with G's diagonal kept as its
// reciprocal, so the loops vectorise, roots and divisions included; cloned for AVX2+FMA.
// (Line by line with std::complex, whose operator* calls __muldc3, the weighted residual
// took 153 us instead of 132, BM_TimeDomainFitnessNoiseWeighted.)
__attribute__((target_clones("arch=x86-64-v3", "default")))
void whitenLines(const double* tr, const double* ti, Eigen::Index stride, const double* noiseIn, const double* noiseOut, double* er,
                 double* ei, Eigen::Index L, Eigen::Index no, double* gRe, double* gIm) {
  auto at = [L](Eigen::Index j, Eigen::Index l) { return (j * (j + 1) / 2 + l) * L; };
  for (Eigen::Index j = 0; j < no; ++j) {
    for (Eigen::Index l = 0; l <= j; ++l) {
      double* vr = gRe + at(j, l);
      double* vi = gIm + at(j, l);
      const double *ar[3], *ai[3], *br[3], *bi[3];
      for (int c = 0; c < 3; ++c)
        ar[c] = tr + (j * 3 + c) * stride, ai[c] = ti + (j * 3 + c) * stride, br[c] = tr + (l * 3 + c) * stride,
        bi[c] = ti + (l * 3 + c) * stride;
      const double* ny = noiseOut + j * L;
      SPUD_IVDEP
      for (Eigen::Index b = 0; b < L; ++b) {  // delta_jl N_y,j + sum_c T_jc conj(T_lc) N_c
        double r = j == l ? ny[b] : 0.0, i = 0.0;
        for (int c = 0; c < 3; ++c) {
          r += (ar[c][b] * br[c][b] + ai[c][b] * bi[c][b]) * noiseIn[c * L + b];
          i += (ai[c][b] * br[c][b] - ar[c][b] * bi[c][b]) * noiseIn[c * L + b];
        }
        vr[b] = r, vi[b] = i;
      }
      for (Eigen::Index m = 0; m < l; ++m) {  // - G_jm conj(G_lm)
        const double *pr = gRe + at(j, m), *pi = gIm + at(j, m), *qr = gRe + at(l, m), *qi = gIm + at(l, m);
        SPUD_IVDEP
        for (Eigen::Index b = 0; b < L; ++b) {
          vr[b] -= pr[b] * qr[b] + pi[b] * qi[b];
          vi[b] -= pi[b] * qr[b] - pr[b] * qi[b];
        }
      }
      if (j == l) {
        for (Eigen::Index b = 0; b < L; ++b) vr[b] = 1.0 / std::sqrt(vr[b]);  // 1 / G_jj
      } else {
        const double* inv = gRe + at(l, l);
        SPUD_IVDEP
        for (Eigen::Index b = 0; b < L; ++b) vr[b] *= inv[b], vi[b] *= inv[b];
      }
    }
    double* wr = er + j * L;
    double* wi = ei + j * L;
    for (Eigen::Index m = 0; m < j; ++m) {  // forward substitution: - G_jm w_m
      const double *pr = gRe + at(j, m), *pi = gIm + at(j, m), *xr = er + m * L, *xi = ei + m * L;
      SPUD_IVDEP
      for (Eigen::Index b = 0; b < L; ++b) {
        wr[b] -= pr[b] * xr[b] - pi[b] * xi[b];
        wi[b] -= pr[b] * xi[b] + pi[b] * xr[b];
      }
    }
    const double* inv = gRe + at(j, j);
    SPUD_IVDEP
    for (Eigen::Index b = 0; b < L; ++b) wr[b] *= inv[b], wi[b] *= inv[b];
  }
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
  nfft_ = dsp::nextPowerOfTwo(2 * n);  // zero padding >= the record: linear, not circular, convolution
  first_ = static_cast<Eigen::Index>(std::llround(opt.skipSeconds * fs));
  last_ = n - static_cast<Eigen::Index>(std::llround(opt.endTrimSeconds * fs));
  if (last_ - first_ < 16)
    throw InputError(rec.label, "skip_seconds leaves fewer than 16 samples to fit");
  const double df = fs / static_cast<double>(nfft_);
  // A band from 0 Hz starts at the first line: DC carries the channels' offsets, which the
  // model (no static input) does not simulate.
  kLo_ = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::ceil(opt.bandLowHz / df)));
  kHi_ = static_cast<Eigen::Index>(std::floor(opt.bandHighHz / df));
  // The response is simulated on every line (DC excluded) so that it can be cut to the
  // record's length exactly like the measurement before both pass the same band filter:
  // filtering the uncut simulation instead leaves the filter's ringing at the record's end
  // in one signal only, which biased support_kr by ~1%.
  const Eigen::Index lines = nfft_ / 2;
  omega_ = Eigen::VectorXd::LinSpaced(lines, df, lines * df) * (2 * std::numbers::pi);
  inputRe_.resize(lines, 3);
  inputIm_.resize(lines, 3);
  for (int c = 0; c < 3; ++c) {
    const Eigen::VectorXcd X = dsp::rfft(rec.interface.row(c).head(n).transpose(), nfft_).segment(1, lines);
    inputRe_.col(c) = X.real();
    inputIm_.col(c) = X.imag();
  }
  samples_ = n;
  // The measured outputs through the study's zero-phase "filter window": zero padding, then
  // every line outside the band removed. Their band lines are kept for the noise weight.
  const Eigen::Index L = kHi_ - kLo_ + 1;
  Eigen::MatrixXcd measuredBand(L, rec.internal.rows());
  measured_.resize(rec.internal.rows(), last_ - first_);
  scale_.resize(rec.internal.rows());
  for (Eigen::Index i = 0; i < rec.internal.rows(); ++i) {
    Eigen::VectorXcd X = dsp::rfft(rec.internal.row(i).head(n).transpose(), nfft_);
    X.head(kLo_).setZero();
    X.tail(X.size() - kHi_ - 1).setZero();
    measuredBand.col(i) = X.segment(kLo_, L);
    measured_.row(i) = dsp::irfft(X, nfft_).segment(first_, last_ - first_).transpose();
    const double ms = measured_.row(i).squaredNorm() / static_cast<double>(measured_.cols());
    if (!(ms > 0.0)) throw InputError(rec.label, "internal channel " + std::to_string(i) + " carries no signal in the band");
    scale_[i] = 1.0 / std::sqrt(ms);
  }
  if (measured_.rows() != model.outputCount())
    throw InputError(rec.label, "the record has " + std::to_string(measured_.rows()) + " internal channels, the model " +
                                    std::to_string(model.outputCount()));
  if (opt.compensateNoise) {
    // The quiet window's Welch segments as the frequency domain's, on this grid's lines.
    const Eigen::VectorXd w = dsp::makeWindow(dsp::Window::Hann, std::min(opt.segment, nfft_));
    const Eigen::Index no = measured_.rows();
    const Eigen::MatrixXd N = noiseFloor(rec, opt, w, nfft_, kLo_, L);
    if (floorsAllowTheNoiseWeight(N, no)) {
      noiseIn_ = N.leftCols(3);
      noiseOut_ = N.rightCols(no);
      // One scale for every whitened residual: the mean over the outputs of
      // mean N_y,i / E[(a_i^meas)^2], the plain eq. 3.5's weight of a unit of output noise,
      // with the 1 / nfft of the spectra (times nfft) and of the backward transform.
      const double nn = static_cast<double>(nfft_) * static_cast<double>(nfft_);
      whitenedScale_ = std::sqrt((N.rightCols(no).colwise().mean().transpose().array() * scale_.array().square()).mean()) / nn;
      measuredSpectrum_ = measuredBand * static_cast<double>(nfft_);  // times nfft, as the simulation's
    }
  }
}

void TimeDomainObjective::cutSimulationSpectrum(const Eigen::MatrixXd& Tre, const Eigen::MatrixXd& Tim, Eigen::Index i,
                                                dsp::RealFftWorkspace& ws) const {
  // Spectrum -> time, cut to the record's length, forward again, lines outside the band removed.
  Eigen::Map<Eigen::VectorXcd> Y = ws.spectrum();
  Y[0] = 0.0;
  outputSpectrum(Tre.col(i * 3).data(), Tim.col(i * 3).data(), Tre.rows(), inputRe_.data(), inputIm_.data(),
                 reinterpret_cast<double*>(Y.data() + 1), omega_.size());
  ws.backward();
  ws.time().tail(nfft_ - samples_).setZero();
  ws.forward();
  Y.head(kLo_).setZero();
  Y.tail(Y.size() - kHi_ - 1).setZero();
}

Eigen::MatrixXd TimeDomainObjective::simulated(const SubstructureParameters& p) const {
  Eigen::MatrixXd Tre, Tim;
  transferOnLines(model_.poleResidue(p), omega_, Tre, Tim);
  dsp::RealFftWorkspace& ws = dsp::threadFftWorkspace(nfft_);
  const double scale = 1.0 / (static_cast<double>(nfft_) * static_cast<double>(nfft_));
  Eigen::MatrixXd out(measured_.rows(), measured_.cols());
  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    cutSimulationSpectrum(Tre, Tim, i, ws);
    ws.backward();
    out.row(i) = ws.time().segment(first_, last_ - first_).transpose() * scale;
  }
  return out;
}

Eigen::VectorXd TimeDomainObjective::residuals(const SubstructureParameters& p) const {
  Eigen::MatrixXd r;
  if (!weighted()) {
    r = measured_ - simulated(p);
    for (Eigen::Index i = 0; i < r.rows(); ++i) r.row(i) *= scale_[i];
  } else {
    Eigen::MatrixXd Tre, Tim;
    transferOnLines(model_.poleResidue(p), omega_, Tre, Tim);
    dsp::RealFftWorkspace& ws = dsp::threadFftWorkspace(nfft_);
    Eigen::Map<Eigen::VectorXcd> Y = ws.spectrum();
    const Eigen::Index no = measured_.rows(), L = kHi_ - kLo_ + 1;
    Eigen::MatrixXd Er(L, no), Ei(L, no);
    for (Eigen::Index i = 0; i < no; ++i) {
      cutSimulationSpectrum(Tre, Tim, i, ws);
      Er.col(i) = measuredSpectrum_.col(i).real() - Y.segment(kLo_, L).real();
      Ei.col(i) = measuredSpectrum_.col(i).imag() - Y.segment(kLo_, L).imag();
    }
    Eigen::MatrixXd gRe(L, no * (no + 1) / 2), gIm(L, no * (no + 1) / 2);
    whitenLines(&Tre(kLo_ - 1, 0), &Tim(kLo_ - 1, 0), Tre.rows(), noiseIn_.data(), noiseOut_.data(), Er.data(), Ei.data(), L, no,
                gRe.data(), gIm.data());
    r.resize(no, measured_.cols());
    for (Eigen::Index i = 0; i < no; ++i) {
      Y.head(kLo_).setZero();  // the backward transform overwrites its input
      Y.tail(Y.size() - kHi_ - 1).setZero();
      for (Eigen::Index b = 0; b < L; ++b) Y[kLo_ + b] = {Er(b, i), Ei(b, i)};
      ws.backward();
      r.row(i) = ws.time().segment(first_, last_ - first_).transpose() * whitenedScale_;
    }
  }
  return Eigen::Map<const Eigen::VectorXd>(r.data(), r.size());
}

double TimeDomainObjective::fitness(const SubstructureParameters& p) const {
  return 1.0 / (opt_.c + residuals(p).squaredNorm());
}

FrequencyDomainObjective::FrequencyDomainObjective(const ReducedSubstructure& model, const SubstructureRecord& rec,
                                                   const ObjectiveOptions& opt)
    : FrequencyDomainObjective(model, std::vector<const SubstructureRecord*>{&rec}, opt) {}

FrequencyDomainObjective::FrequencyDomainObjective(const ReducedSubstructure& model,
                                                   const std::vector<const SubstructureRecord*>& records, const ObjectiveOptions& opt)
    : model_(model), opt_(opt) {
  if (records.empty()) throw InputError("identification", "no record to fit");
  const SubstructureRecord& rec = *records.front();
  const double fs = rec.sampleRate;
  const Eigen::Index first = static_cast<Eigen::Index>(std::llround(opt.skipSeconds * fs)), n = opt.samples;
  const bool iv = opt.instrumentalVariable;
  const Eigen::Index no = rec.internal.rows(), nc = 3 + no + (iv ? 1 : 0);
  for (const SubstructureRecord* r : records) {
    validateRecord(*r, opt.samples, r->label);
    checkOptions(opt, r->sampleRate, r->label);
    if (r->sampleRate != fs)
      throw InputError(r->label, "sampled at " + std::to_string(r->sampleRate) + " Hz, unlike " + rec.label + " (" +
                                     std::to_string(fs) + " Hz): pooled records must share one sample rate");
    if (r->internal.rows() != no)
      throw InputError(r->label, "has " + std::to_string(r->internal.rows()) + " internal channels, unlike " + rec.label);
    if (iv && r->force.size() == 0)
      throw InputError(r->label, "the instrumental-variable fit needs the hull force channel, and this record has none");
  }
  if (n - first < opt.segment)
    throw InputError(rec.label, "after skip_seconds the record holds " + std::to_string(n - first) +
                                    " samples, less than one spectral segment of " + std::to_string(opt.segment));
  if (opt.nfft < opt.segment) throw InputError(rec.label, "the FFT length must not be shorter than the segment");
  const double df = fs / static_cast<double>(opt.nfft);
  const Eigen::Index kLo = static_cast<Eigen::Index>(std::ceil(opt.bandLowHz / df)),
                     kHi = static_cast<Eigen::Index>(std::floor(opt.bandHighHz / df));
  const Eigen::Index p = opt.parzenLines, a = std::max<Eigen::Index>(0, kLo - p), b = std::min<Eigen::Index>(opt.nfft / 2, kHi + p);
  // Hann-windowed segments with 50% overlap, zero-padded: S = E[X X^H] on lines a..b, the
  // expectation taken over every record's segments.
  const Eigen::VectorXd w = dsp::makeWindow(dsp::Window::Hann, opt.segment);
  std::vector<Eigen::MatrixXcd> S(static_cast<size_t>(b - a + 1), Eigen::MatrixXcd::Zero(nc, nc));
  int segments = 0;
  Eigen::MatrixXcd X(b - a + 1, nc);
  for (const SubstructureRecord* r : records) {
    auto channel = [&](Eigen::Index c, Eigen::Index s) -> Eigen::VectorXd {
      if (c < 3 + no) return channelRow(*r, c).segment(s, opt.segment).transpose();
      return r->force.segment(s, opt.segment);  // the instrument
    };
    for (Eigen::Index s = first; s + opt.segment <= n; s += opt.segment / 2, ++segments) {
      for (Eigen::Index c = 0; c < nc; ++c) X.col(c) = dsp::rfft(channel(c, s).cwiseProduct(w), opt.nfft).segment(a, b - a + 1);
      for (Eigen::Index k = 0; k <= b - a; ++k) S[static_cast<size_t>(k)] += X.row(k).transpose() * X.row(k).conjugate();
    }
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
  // Lines x entries (row-major block entries r * cols + c), each entry contiguous over
  // the band lines for the vectorised evaluation.
  const Eigen::Index L = kHi - kLo + 1;
  Eigen::MatrixXcd saa(L, 9), syy(L, no * no);
  if (iv) saf_ = Eigen::MatrixXcd(L, 3), syf_ = Eigen::MatrixXcd(L, no);
  for (Eigen::Index k = kLo; k <= kHi; ++k) {
    const Eigen::MatrixXcd& m = S[static_cast<size_t>(k - a)];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) saa(k - kLo, r * 3 + c) = m(r, c);
    for (Eigen::Index r = 0; r < no; ++r)
      for (Eigen::Index c = 0; c < no; ++c) syy(k - kLo, r * no + c) = m(3 + r, 3 + c);
    if (iv) {
      for (int r = 0; r < 3; ++r) saf_(k - kLo, r) = m(r, nc - 1);
      for (Eigen::Index r = 0; r < no; ++r) syf_(k - kLo, r) = m(3 + r, nc - 1);
    }
  }
  saaFactor_ = hermitianFactor3(saa);
  noiseIn_ = Eigen::MatrixXd::Zero(L, 3);
  if (opt.compensateNoise && !iv) {  // the instrument's cross-spectra need none
    Eigen::MatrixXd N = Eigen::MatrixXd::Zero(L, 3 + no);
    for (const SubstructureRecord* r : records) N += noiseFloor(*r, opt, w, opt.nfft, kLo, L) / static_cast<double>(records.size());
    noiseIn_ = N.leftCols(3);
    for (Eigen::Index j = 0; j < no; ++j) syy.col(j * no + j) -= N.col(3 + j).cast<std::complex<double>>();
    if (floorsAllowTheNoiseWeight(N, no)) {
      noiseOut_ = N.rightCols(no);
      power_.resize(L, no);
      for (Eigen::Index j = 0; j < no; ++j) power_.col(j) = syy.col(j * no + j).real().cwiseMax(0.0);
    }
  }
  syyRe_ = syy.real(), syyIm_ = syy.imag();
  freqHz_ = Eigen::VectorXd::LinSpaced(kHi - kLo + 1, kLo * df, kHi * df);
  omega_ = freqHz_ * (2 * std::numbers::pi);
  // Mean squares over every record's fitted samples.
  const double used = static_cast<double>((n - first) * static_cast<Eigen::Index>(records.size()));
  Eigen::VectorXd ms = Eigen::VectorXd::Zero(no);
  double mf = 0.0;
  for (const SubstructureRecord* r : records) {
    for (Eigen::Index i = 0; i < no; ++i) ms[i] += r->internal.row(i).segment(first, n - first).squaredNorm() / used;
    if (iv) mf += r->force.segment(first, n - first).squaredNorm() / used;
  }
  weight_ = (ms * ms.transpose()).cwiseSqrt().cwiseInverse();
  if (iv) ivWeight_ = (ms * mf).cwiseSqrt().cwiseInverse();
  if (no != model.outputCount())
    throw InputError(rec.label, "the record has " + std::to_string(no) + " internal channels, the model " + std::to_string(model.outputCount()));
}

namespace {

constexpr Eigen::Index kLineChunk = 128;

// Everything the eq. 4.1 sum reads, entries contiguous over the L band lines.
struct CrossTerms {
  const double *tr, *ti;          // transfer, L x (no * 3)
  const double* saaFactor;        // S_aa = L L^H, L x 9
  const double *syyR, *syyI;      // S_yy^meas, L x (no * no)
  const double* weight;           // no x no, column-major
  const double* noise;            // N_a, L x 3 (zero without noise compensation)
  Eigen::Index no, L;
  // The errors-in-variables weight (null: none): N_y and the measured auto-PSD less N_y, L x no.
  const double *noiseOut = nullptr, *power = nullptr;
};

// (T N_a T^H)_jl on line k: sum_c N_c T_jc conj(T_lc), the expected share of the interface
// noise in the modelled cross-spectrum, which the model takes off.
__attribute__((always_inline)) inline void inputNoiseTerm(const CrossTerms& t, Eigen::Index j, Eigen::Index l, Eigen::Index k,
                                                          double& re, double& im) {
  const Eigen::Index L = t.L;
  re = 0.0, im = 0.0;
  for (int c = 0; c < 3; ++c) {
    const double n = t.noise[c * L + k], u = t.tr[(j * 3 + c) * L + k], v = t.ti[(j * 3 + c) * L + k],
                 a = t.tr[(l * 3 + c) * L + k], b = t.ti[(l * 3 + c) * L + k];
    re += n * (u * a + v * b);
    im += n * (v * a - u * b);
  }
}

// Per output j on lines k0..k0+n-1 into v[j * kLineChunk + k]: the residual's noise PSD at
// the true parameters, v_j = N_y,j + (T N_a T^H)_jj.
__attribute__((always_inline)) inline void residualNoise(const CrossTerms& t, Eigen::Index k0, Eigen::Index n, double* v) {
  for (Eigen::Index j = 0; j < t.no; ++j)
    SPUD_IVDEP
    for (Eigen::Index k = 0; k < n; ++k) {
      double nr, ni;
      inputNoiseTerm(t, j, j, k0 + k, nr, ni);
      v[j * kLineChunk + k] = t.noiseOut[j * t.L + k0 + k] + nr;
    }
}

// The weight of term (j, l) on line k: sqrt(sigma_ref^2 / sigma^2) with the Welch
// estimate's variance of the residual at the true parameters, sigma^2 ~ P_j v_l + P_l v_j +
// v_j v_l (P the output PSD, v the residual's noise PSD), and sigma_ref^2 the same with the
// outputs' own noise N_y for v. 1 where the input noise is negligible; below 1 where the
// resonance amplifies it, so that its share weighs the same whatever the parameters.
__attribute__((always_inline)) inline double noiseWeight(double pj, double pl, double nj, double nl, double vj, double vl) {
  return std::sqrt((pj * nl + pl * nj + nj * nl) / (pj * vl + pl * vj + vj * vl));
}

// W = T L on lines k0..k0+n-1, wr/wi[(j * 3 + d) * kLineChunk + k], so that
// T S_aa T^H = W W^H. Inlined into each clone of its callers.
__attribute__((always_inline)) inline void factorProduct(const CrossTerms& t, Eigen::Index k0, Eigen::Index n, double* wr,
                                                         double* wi) {
  const Eigen::Index L = t.L;
  const double* f = t.saaFactor + k0;
  const double *l00 = f, *l10r = f + L, *l10i = f + 2 * L, *l20r = f + 3 * L, *l20i = f + 4 * L, *l11 = f + 5 * L,
               *l21r = f + 6 * L, *l21i = f + 7 * L, *l22 = f + 8 * L;
  for (Eigen::Index j = 0; j < t.no; ++j) {
    const double *a0r = t.tr + (j * 3) * L + k0, *a0i = t.ti + (j * 3) * L + k0;
    const double *a1r = a0r + L, *a1i = a0i + L, *a2r = a1r + L, *a2i = a1i + L;
    double* __restrict w0r = wr + (j * 3) * kLineChunk;
    double* __restrict w0i = wi + (j * 3) * kLineChunk;
    double* __restrict w1r = w0r + kLineChunk;
    double* __restrict w1i = w0i + kLineChunk;
    double* __restrict w2r = w1r + kLineChunk;
    double* __restrict w2i = w1i + kLineChunk;
    // (SPUD_IVDEP: the 21 arrays defeat GCC's runtime alias checks, which left this loop scalar;
    // the outputs are the chunk's own buffers, disjoint from every input.)
    SPUD_IVDEP
    for (Eigen::Index k = 0; k < n; ++k) {
      // W_j0 = T_j0 l00 + T_j1 l10 + T_j2 l20, W_j1 = T_j1 l11 + T_j2 l21, W_j2 = T_j2 l22
      w0r[k] = a0r[k] * l00[k] + a1r[k] * l10r[k] - a1i[k] * l10i[k] + a2r[k] * l20r[k] - a2i[k] * l20i[k];
      w0i[k] = a0i[k] * l00[k] + a1r[k] * l10i[k] + a1i[k] * l10r[k] + a2r[k] * l20i[k] + a2i[k] * l20r[k];
      w1r[k] = a1r[k] * l11[k] + a2r[k] * l21r[k] - a2i[k] * l21i[k];
      w1i[k] = a1i[k] * l11[k] + a2r[k] * l21i[k] + a2i[k] * l21r[k];
      w2r[k] = a2r[k] * l22[k];
      w2i[k] = a2i[k] * l22[k];
    }
  }
}

// Lines k0..k0+n-1: acc[k] += sum over j <= l of w_jl |S^meas_jl - (W W^H - T N_a T^H)_jl|; the terms
// also go to residuals[k * pairs + pair] when given. An auto-spectrum is real in both, so
// its term is an absolute value. All inner loops run over lines (vectorised); cloned for
// AVX2+FMA where the CPU has it.
__attribute__((target_clones("arch=x86-64-v3", "default")))
void crossResidualChunk(const CrossTerms& t, Eigen::Index k0, Eigen::Index n, double* wr, double* wi, double* v, double* acc,
                        double* residuals) {
  const Eigen::Index L = t.L, no = t.no, pairs = no * (no + 1) / 2;
  factorProduct(t, k0, n, wr, wi);
  if (t.noiseOut) residualNoise(t, k0, n, v);
  Eigen::Index pair = 0;
  for (Eigen::Index j = 0; j < no; ++j)
    for (Eigen::Index l = j; l < no; ++l, ++pair) {
      const double* mr = t.syyR + (j * no + l) * L + k0;
      const double* mi = t.syyI + (j * no + l) * L + k0;
      const double w = t.weight[l * no + j];
      const double *ajr = wr + j * 3 * kLineChunk, *aji = wi + j * 3 * kLineChunk;
      const double *alr = wr + l * 3 * kLineChunk, *ali = wi + l * 3 * kLineChunk;
      double r[kLineChunk];
      // (SPUD_IVDEP: reading T again for the noise term made GCC's alias checks give up on
      // these loops; acc and r are disjoint from every input.)
      if (j == l) {
        SPUD_IVDEP
        for (Eigen::Index k = 0; k < n; ++k) {
          double s = 0.0, nr, ni;  // (W W^H)_jj = sum_d |W_jd|^2
          for (int d = 0; d < 3; ++d) s += ajr[d * kLineChunk + k] * ajr[d * kLineChunk + k] + aji[d * kLineChunk + k] * aji[d * kLineChunk + k];
          inputNoiseTerm(t, j, j, k0 + k, nr, ni);
          r[k] = std::fabs(mr[k] - s + nr) * w;
        }
      } else {
        SPUD_IVDEP
        for (Eigen::Index k = 0; k < n; ++k) {
          double sr = 0.0, si = 0.0;  // (W W^H)_jl = sum_d W_jd conj(W_ld)
          for (int d = 0; d < 3; ++d) {
            const double a = alr[d * kLineChunk + k], b = ali[d * kLineChunk + k];
            const double u = ajr[d * kLineChunk + k], v = aji[d * kLineChunk + k];
            sr += u * a + v * b;
            si += v * a - u * b;
          }
          double nr, ni;
          inputNoiseTerm(t, j, l, k0 + k, nr, ni);
          const double dr = mr[k] - sr + nr, di = mi[k] - si + ni;
          r[k] = std::sqrt(dr * dr + di * di) * w;
        }
      }
      if (t.noiseOut) {
        const double *pj = t.power + j * L + k0, *pl = t.power + l * L + k0, *nj = t.noiseOut + j * L + k0,
                     *nl = t.noiseOut + l * L + k0, *vj = v + j * kLineChunk, *vl = v + l * kLineChunk;
        SPUD_IVDEP
        for (Eigen::Index k = 0; k < n; ++k) r[k] *= noiseWeight(pj[k], pl[k], nj[k], nl[k], vj[k], vl[k]);
      }
      for (Eigen::Index k = 0; k < n; ++k) acc[k] += r[k];
      // Apart from the loops above, which a conditional scattered store kept scalar.
      if (residuals)
        for (Eigen::Index k = 0; k < n; ++k) residuals[(k0 + k) * pairs + pair] = r[k];
    }
}

// (W W^H - T N_a T^H)_jj on lines k0..k0+n-1 into psd (outputs x lines, column-major).
void autoSpectraChunk(const CrossTerms& t, Eigen::Index k0, Eigen::Index n, double* wr, double* wi, Eigen::MatrixXd& psd) {
  factorProduct(t, k0, n, wr, wi);
  for (Eigen::Index j = 0; j < t.no; ++j)
    for (Eigen::Index k = 0; k < n; ++k) {
      double s = 0.0, nr, ni;
      for (int d = 0; d < 3; ++d) {
        const Eigen::Index i = (j * 3 + d) * kLineChunk + k;
        s += wr[i] * wr[i] + wi[i] * wi[i];
      }
      inputNoiseTerm(t, j, j, k0 + k, nr, ni);
      psd(j, k0 + k) = s - nr;
    }
}

}  // namespace

double FrequencyDomainObjective::evaluate(const SubstructureParameters& p, Eigen::VectorXd* residuals) const {
  Eigen::MatrixXd Tre, Tim;
  transferOnLines(model_.poleResidue(p), omega_, Tre, Tim);
  const Eigen::Index no = weight_.rows(), L = omega_.size();
  if (saf_.size()) {  // instrumental variable: S_yf = T S_af
    if (residuals) residuals->resize(L * no);
    double sum = 0.0;
    for (Eigen::Index k = 0; k < L; ++k)
      for (Eigen::Index j = 0; j < no; ++j) {
        double re = syf_(k, j).real(), im = syf_(k, j).imag();
        for (int c = 0; c < 3; ++c) {
          const double a = Tre(k, j * 3 + c), b = Tim(k, j * 3 + c), sr = saf_(k, c).real(), si = saf_(k, c).imag();
          re -= a * sr - b * si;
          im -= a * si + b * sr;
        }
        const double r = std::sqrt(re * re + im * im) * ivWeight_[j];
        sum += r;
        if (residuals) (*residuals)[k * no + j] = r;
      }
    return sum;
  }
  if (residuals) residuals->resize(L * no * (no + 1) / 2);
  CrossTerms t{Tre.data(), Tim.data(), saaFactor_.data(), syyRe_.data(), syyIm_.data(), weight_.data(), noiseIn_.data(), no, L};
  if (weighted()) t.noiseOut = noiseOut_.data(), t.power = power_.data();
  // Chunk buffers: W = T L (real and imaginary parts), then v.
  std::vector<double> u(static_cast<size_t>(7 * no * kLineChunk)), acc(static_cast<size_t>(kLineChunk), 0.0);
  for (Eigen::Index k0 = 0; k0 < L; k0 += kLineChunk)
    crossResidualChunk(t, k0, std::min(kLineChunk, L - k0), u.data(), u.data() + no * 3 * kLineChunk, u.data() + no * 6 * kLineChunk,
                       acc.data(), residuals ? residuals->data() : nullptr);
  double sum = 0.0;
  for (double a : acc) sum += a;
  return sum;
}

Eigen::VectorXd FrequencyDomainObjective::residuals(const SubstructureParameters& p) const {
  Eigen::VectorXd r;
  evaluate(p, &r);
  return r;
}

double FrequencyDomainObjective::fitness(const SubstructureParameters& p) const { return 1.0 / (opt_.c + evaluate(p, nullptr)); }

Eigen::MatrixXd FrequencyDomainObjective::measuredPsd() const {
  const Eigen::Index no = weight_.rows();
  Eigen::MatrixXd out(no, omega_.size());
  for (Eigen::Index j = 0; j < no; ++j) out.row(j) = syyRe_.col(j * no + j).transpose();
  return out;
}

Eigen::MatrixXd FrequencyDomainObjective::simulatedPsd(const SubstructureParameters& p) const {
  Eigen::MatrixXd Tre, Tim;
  transferOnLines(model_.poleResidue(p), omega_, Tre, Tim);
  const Eigen::Index no = weight_.rows(), L = omega_.size();
  const CrossTerms t{Tre.data(), Tim.data(), saaFactor_.data(), syyRe_.data(), syyIm_.data(), weight_.data(), noiseIn_.data(), no, L};
  std::vector<double> w(static_cast<size_t>(2 * no * 3 * kLineChunk));
  Eigen::MatrixXd out(no, L);
  for (Eigen::Index k0 = 0; k0 < L; k0 += kLineChunk)
    autoSpectraChunk(t, k0, std::min(kLineChunk, L - k0), w.data(), w.data() + no * 3 * kLineChunk, out);
  return out;
}

}  // namespace spud::ident
