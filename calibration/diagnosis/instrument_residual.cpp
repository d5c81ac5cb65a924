#include "calibration/diagnosis/instrument_residual.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <numbers>

#include "core/dsp/fft.h"
#include "core/util/error.h"

namespace spud::diag {

using C = std::complex<double>;

InstrumentResidual::InstrumentResidual(const ident::SubstructureRecord& rec, const ResidualOptions& o) {
  label_ = rec.label;
  fs_ = rec.sampleRate;
  gyroDifferentiated_ = rec.gyroDifferentiated;
  n_ = rec.interface.cols();
  if (rec.force.size() != n_)
    throw InputError("shaker record " + rec.label,
                     "the diagnosis needs the hull force channel as its instrument (a quantity \"force\" channel in the session)");
  first_ = static_cast<Eigen::Index>(std::lround(o.skipSeconds * fs_));
  last_ = n_ - static_cast<Eigen::Index>(std::lround(o.endTrimSeconds * fs_));
  const Eigen::Index W = o.segment;
  for (Eigen::Index s = first_; s + W <= last_; s += W / 2) starts_.push_back(s);
  if (starts_.size() < 4)
    throw InputError("shaker record " + rec.label, "too short for the diagnosis: " + std::to_string(n_) + " samples give " +
                                                       std::to_string(starts_.size()) + " Welch segments of " +
                                                       std::to_string(W) + " after skip_seconds (at least 4 needed)");
  // Circular convolution on the padded record: the response to the record's last samples
  // wraps onto its start. A kept sample sees that wrap at a lag of at least wrapSeconds(),
  // the padding and the skipped start together; the padding of one record length keeps
  // that lag long enough for a lightly damped fit (the diagnosis's damping floor,
  // diagnosis.cpp) and resolves a resonance 4 times narrower than the record alone.
  nfft_ = dsp::fastFftLength(2 * n_ + first_);
  A_.resize(3, nfft_ / 2 + 1);
  Y_.resize(rec.internal.rows(), nfft_ / 2 + 1);
  for (int c = 0; c < 3; ++c) A_.row(c) = dsp::rfft(rec.interface.row(c).transpose(), nfft_).transpose();
  for (Eigen::Index j = 0; j < rec.internal.rows(); ++j) Y_.row(j) = dsp::rfft(rec.internal.row(j).transpose(), nfft_).transpose();
  window_.resize(W);
  for (Eigen::Index i = 0; i < W; ++i) window_[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(W));
  scale_ = 2.0 / (fs_ * window_.squaredNorm() * static_cast<double>(starts_.size()));
  F_.resize(W / 2 + 1, static_cast<Eigen::Index>(starts_.size()));
  for (size_t s = 0; s < starts_.size(); ++s)
    F_.col(static_cast<Eigen::Index>(s)) = dsp::rfft(rec.force.segment(starts_[s], W).cwiseProduct(window_), W);
}

std::vector<Eigen::Index> InstrumentResidual::welchLines(double loHz, double hiHz) const {
  const Eigen::Index W = window_.size();
  const double dfw = fs_ / static_cast<double>(W);
  const bool limited = loHz > 0.0 || hiHz < fs_ / 2.0;
  std::vector<Eigen::Index> lines;
  for (Eigen::Index q = 1; q < W / 2; ++q) {
    const double f = dfw * static_cast<double>(q);
    if (!limited || (f >= loHz + dfw && f <= hiHz - dfw)) lines.push_back(q);
  }
  return lines;
}

std::shared_ptr<const InstrumentResidual::Band> InstrumentResidual::band(Eigen::Index k0, Eigen::Index k1,
                                                                         const std::vector<Eigen::Index>& lines) const {
  std::lock_guard<std::mutex> lock(*cacheMutex_);
  auto& slot = bandCache_[{k0, k1}];
  if (slot) return slot;
  const Eigen::Index L = nfft_ / 2 + 1, W = window_.size(), J = Y_.rows(), S = static_cast<Eigen::Index>(starts_.size());
  auto b = std::make_shared<Band>();
  b->outputSegments.resize(W / 2 + 1, S * J);
  b->noiseLevel.resize(3 + J);
  const double dfw = fs_ / static_cast<double>(W), nEff = averages();
  const auto nl = static_cast<Eigen::Index>(lines.size());
  Eigen::VectorXcd Xb(L), XS(W / 2 + 1);
  std::vector<double> perShape(lines.size());
  for (Eigen::Index c = 0; c < 3 + J; ++c) {
    Xb.setZero();
    Xb.segment(k0, k1 - k0 + 1) = (c < 3 ? A_.row(c) : Y_.row(c - 3)).segment(k0, k1 - k0 + 1).transpose();
    const Eigen::VectorXd x = dsp::irfft(Xb, nfft_).head(n_);
    Eigen::VectorXd Sxx = Eigen::VectorXd::Zero(nl), Sff = Eigen::VectorXd::Zero(nl);
    Eigen::VectorXcd Sxf = Eigen::VectorXcd::Zero(nl);
    for (Eigen::Index s = 0; s < S; ++s) {
      XS = dsp::rfft(x.segment(starts_[static_cast<size_t>(s)], W).cwiseProduct(window_), W);
      if (c >= 3) b->outputSegments.col(s * J + (c - 3)) = XS;
      for (Eigen::Index i = 0; i < nl; ++i) {
        const C X = XS[lines[static_cast<size_t>(i)]], F = F_(lines[static_cast<size_t>(i)], s);
        Sxx[i] += std::norm(X);
        Sxf[i] += X * std::conj(F);
        Sff[i] += std::norm(F);
      }
    }
    for (Eigen::Index i = 0; i < nl; ++i) {
      const double incoherent = std::max(Sxx[i] - std::norm(Sxf[i]) / std::max(Sff[i], 1e-300), 0.0);
      // The incoherent part of n averages lacks 1/n of the noise: the fitted coherence.
      perShape[static_cast<size_t>(i)] = scale_ * incoherent * nEff / std::max(nEff - 1.0, 1.0) /
                                         noiseShape(c, 2.0 * std::numbers::pi * dfw * static_cast<double>(lines[static_cast<size_t>(i)]));
    }
    std::nth_element(perShape.begin(), perShape.begin() + static_cast<std::ptrdiff_t>(perShape.size() / 2), perShape.end());
    b->noiseLevel[c] = perShape.empty() ? 0.0 : perShape[perShape.size() / 2];
  }
  slot = b;
  return slot;
}

ResidualSpectra InstrumentResidual::spectra(const DynamicPrediction& m, double loHz, double hiHz) const {
  const Eigen::Index L = nfft_ / 2 + 1, W = window_.size();
  const double df = fs_ / static_cast<double>(nfft_), dfw = fs_ / static_cast<double>(W);
  const Eigen::Index k0 = std::max<Eigen::Index>(1, static_cast<Eigen::Index>(std::ceil(loHz / df)));
  const Eigen::Index k1 = std::min<Eigen::Index>(L - 2, static_cast<Eigen::Index>(std::floor(hiHz / df)));
  Eigen::VectorXd omega(k1 - k0 + 1);
  for (Eigen::Index k = k0; k <= k1; ++k) omega[k - k0] = 2.0 * std::numbers::pi * df * static_cast<double>(k);
  Eigen::MatrixXd Tre, Tim;  // lines x (outputs * 3)
  ident::transferOnLines(m.model->poleResidue(m.parameters), omega, Tre, Tim);
  const Eigen::Index J = Y_.rows();
  // Band-limited residual time series; the measured one's segment spectra depend on the
  // band only and come from the cache.
  const std::vector<Eigen::Index> lines = welchLines(loHz, hiHz);
  const std::shared_ptr<const Band> measured = band(k0, k1, lines);
  const Eigen::MatrixXcd* YS = &measured->outputSegments;
  // Each channel's gain on every line, once: per output the residual and the predicted
  // noise use it for every input (calling the gain there cost the diagnosis 15%).
  Eigen::MatrixXcd gain;  // (3 + outputs) x lines; empty: every gain 1
  if (m.gain) {
    gain.resize(3 + J, k1 - k0 + 1);
    for (Eigen::Index k = 0; k < gain.cols(); ++k)
      for (Eigen::Index c = 0; c < gain.rows(); ++c) gain(c, k) = m.gain(static_cast<int>(c), omega[k]);
  }
  Eigen::MatrixXd r(J, n_);
  Eigen::VectorXcd Rb(L);
  for (Eigen::Index j = 0; j < J; ++j) {
    Rb.setZero();
    for (Eigen::Index k = k0; k <= k1; ++k) {
      const Eigen::Index line = k - k0;
      C sim = 0.0;
      for (int c = 0; c < 3; ++c) {
        const C t(Tre(line, j * 3 + c), Tim(line, j * 3 + c));
        sim += gain.size() ? t * A_(c, k) / gain(c, line) : t * A_(c, k);
      }
      if (gain.size()) sim *= gain(3 + j, line);
      Rb[k] = Y_(j, k) - sim;
    }
    r.row(j) = dsp::irfft(Rb, nfft_).head(n_).transpose();
  }
  const Eigen::Index nl = static_cast<Eigen::Index>(lines.size());
  ResidualSpectra out;
  out.freqHz.resize(nl);
  out.Srf = Eigen::MatrixXcd::Zero(J, nl);
  out.Syf = Eigen::MatrixXcd::Zero(J, nl);
  out.Srr = Eigen::MatrixXd::Zero(J, nl);
  out.Syy = Eigen::MatrixXd::Zero(J, nl);
  out.Sss = Eigen::MatrixXd::Zero(J, nl);
  out.Sff = Eigen::VectorXd::Zero(nl);
  for (Eigen::Index i = 0; i < nl; ++i) out.freqHz[i] = dfw * static_cast<double>(lines[static_cast<size_t>(i)]);
  // The residual's noise PSD on each Welch line: |T g_y / g_c|^2 averaged over the fine
  // lines within the line's noise bandwidth (1.5 bins for Hann), times each channel's level.
  if (m.predictNoise) {
    out.Snn.resize(J, nl);
    for (Eigen::Index i = 0; i < nl; ++i) {
      const double w = 2.0 * std::numbers::pi * out.freqHz[i];
      const Eigen::Index a = std::max(k0, static_cast<Eigen::Index>(std::ceil((out.freqHz[i] - 0.75 * dfw) / df)));
      const Eigen::Index e = std::min(k1, static_cast<Eigen::Index>(std::floor((out.freqHz[i] + 0.75 * dfw) / df)));
      for (Eigen::Index j = 0; j < J; ++j) {
        double passed = 0.0;
        for (int c = 0; c < 3; ++c) {
          double t2 = 0.0;
          for (Eigen::Index k = a; k <= e; ++k) {
            const C t(Tre(k - k0, j * 3 + c), Tim(k - k0, j * 3 + c));
            t2 += std::norm(gain.size() ? t * gain(3 + j, k - k0) / gain(c, k - k0) : t);
          }
          passed += t2 / static_cast<double>(std::max<Eigen::Index>(e - a + 1, 1)) * measured->noiseLevel[c] * noiseShape(c, w);
        }
        out.Snn(j, i) = measured->noiseLevel[3 + j] + passed;
      }
    }
  }
  if (m.crossSpectra) out.Crr.assign(static_cast<size_t>(nl), Eigen::MatrixXcd::Zero(J, J));
  Eigen::MatrixXcd RSall(W / 2 + 1, J);  // one segment's residual spectra, every output
  for (size_t s = 0; s < starts_.size(); ++s) {
    const Eigen::VectorXcd& F = F_.col(static_cast<Eigen::Index>(s));
    for (Eigen::Index i = 0; i < nl; ++i) out.Sff[i] += std::norm(F[lines[static_cast<size_t>(i)]]);
    for (Eigen::Index j = 0; j < J; ++j) {
      const Eigen::VectorXd rs = r.row(j).segment(starts_[s], W).transpose().cwiseProduct(window_);
      const Eigen::VectorXcd RS = dsp::rfft(rs, W);
      RSall.col(j) = RS;
      const auto YSj = YS->col(static_cast<Eigen::Index>(s * static_cast<size_t>(J)) + j);
      const Eigen::VectorXcd SS = YSj - RS;
      for (Eigen::Index i = 0; i < nl; ++i) {
        const Eigen::Index q = lines[static_cast<size_t>(i)];
        out.Srf(j, i) += RS[q] * std::conj(F[q]);
        out.Syf(j, i) += YSj[q] * std::conj(F[q]);
        out.Srr(j, i) += std::norm(RS[q]);
        out.Syy(j, i) += std::norm(YSj[q]);
        out.Sss(j, i) += std::norm(SS[q]);
      }
    }
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(out.Crr.size()); ++i) {
      const auto v = RSall.row(lines[static_cast<size_t>(i)]);
      out.Crr[static_cast<size_t>(i)].noalias() += v.transpose() * v.conjugate();
    }
  }
  out.Srf *= scale_;
  out.Syf *= scale_;
  out.Srr *= scale_;
  out.Syy *= scale_;
  out.Sss *= scale_;
  out.Sff *= scale_;
  for (Eigen::MatrixXcd& c : out.Crr) c *= scale_;
  out.nEff = averages();
  return out;
}

double whitenedLine(const ResidualSpectra& s, Eigen::Index i, const Eigen::VectorXd& modelForm) {
  if (static_cast<size_t>(i) >= s.Crr.size()) throw std::logic_error("whitenedLine: spectra made without DynamicPrediction::crossSpectra");
  const Eigen::VectorXcd v = s.Srf.col(i);
  Eigen::MatrixXcd c = (s.Crr[static_cast<size_t>(i)] * s.Sff[i] - v * v.adjoint()) / std::max(s.nEff - 1.0, 1.0);
  // As residualNoise: at least 1% of each output's whole S_rr S_ff / (n_eff - 1), where
  // the residual is nearly all model error and the difference above is rounding.
  for (Eigen::Index j = 0; j < c.rows(); ++j) {
    const double all = s.Srr(j, i) * s.Sff[i] / std::max(s.nEff - 1.0, 1.0);
    c(j, j) = std::max(c(j, j).real(), 0.01 * all) + (modelForm.size() ? modelForm[j] : 0.0);
  }
  const Eigen::LDLT<Eigen::MatrixXcd> ldlt(c);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) {
    double t = 0.0;  // not positive definite (rounding): the outputs as if independent
    for (Eigen::Index j = 0; j < c.rows(); ++j) t += std::norm(v[j]) / std::max(c(j, j).real(), 1e-300);
    return t;
  }
  return std::max(0.0, (v.adjoint() * ldlt.solve(v))(0, 0).real());
}

LineMoments hotellingMoments(Eigen::Index outputs, double nEff) {
  const double J = static_cast<double>(outputs), m = nEff - 1.0;
  LineMoments out;
  const double d1 = 2.0 * J, d2 = 2.0 * (m - J + 1.0);
  if (d2 <= 4.0) {  // too few averages for the F moments: chi-square (C taken as known)
    out.mean = J, out.variance = J * kHannLineVarianceFactor;
    return out;
  }
  const double a = m * J / (m - J + 1.0);
  out.mean = a * d2 / (d2 - 2.0);
  out.variance = a * a * 2.0 * d2 * d2 * (d1 + d2 - 2.0) / (d1 * (d2 - 2.0) * (d2 - 2.0) * (d2 - 4.0)) * kHannLineVarianceFactor;
  return out;
}

}  // namespace spud::diag
