// Issue 11: the objectives' fast paths (pole-residue transfer with the high-mode series,
// the Cholesky form of T S_aa T^H, the aligned FFT workspace) against eqs. 3.5 and 4.1
// written out the straightforward way: the reference modal sum
// (ReducedSubstructure::transfer), complex matrices per line, plain FFTs.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <iostream>
#include <numbers>

#include "core/dsp/fft.h"
#include "core/dsp/parzen.h"
#include "core/dsp/welch.h"
#include "core/identification/objectives.h"
#include "ident_fixture.h"

using namespace spud;
using namespace spud::ident;
using spud::test::lab;

namespace {

Eigen::Index nextPow2(Eigen::Index n) {
  Eigen::Index p = 1;
  while (p < n) p <<= 1;
  return p;
}

// Eq. 3.5: both signals cut to the record, band-filtered by zeroing the lines outside the
// band of the zero-padded FFT, compared after skip_seconds and before the end trim.
double timeDomainSum(const ReducedSubstructure& model, const SubstructureRecord& rec, const ObjectiveOptions& o,
                     const SubstructureParameters& p) {
  const Eigen::Index n = o.samples, nfft = nextPow2(2 * n), lines = nfft / 2;
  const double fs = rec.sampleRate, df = fs / static_cast<double>(nfft);
  const Eigen::Index first = std::llround(o.skipSeconds * fs), last = n - std::llround(o.endTrimSeconds * fs);
  const Eigen::Index kLo = static_cast<Eigen::Index>(std::ceil(o.bandLowHz / df)),
                     kHi = static_cast<Eigen::Index>(std::floor(o.bandHighHz / df));
  auto filter = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXcd X = dsp::rfft(x.head(n), nfft);
    for (Eigen::Index k = 0; k < X.size(); ++k)
      if (k < kLo || k > kHi) X[k] = 0.0;
    return Eigen::VectorXd(dsp::irfft(X, nfft).head(n));
  };
  Eigen::VectorXd omega(lines);
  for (Eigen::Index k = 1; k <= lines; ++k) omega[k - 1] = 2 * std::numbers::pi * df * static_cast<double>(k);
  std::vector<Eigen::MatrixXcd> T;
  model.transfer(p, omega, T);
  std::vector<Eigen::VectorXcd> X;
  for (int c = 0; c < 3; ++c) X.push_back(dsp::rfft(rec.interface.row(c).head(n).transpose(), nfft));
  double sum = 0.0;
  for (Eigen::Index i = 0; i < rec.internal.rows(); ++i) {
    Eigen::VectorXcd Y = Eigen::VectorXcd::Zero(lines + 1);
    for (Eigen::Index k = 1; k <= lines; ++k)
      for (int c = 0; c < 3; ++c) Y[k] += T[static_cast<size_t>(k - 1)](i, c) * X[static_cast<size_t>(c)][k];
    const Eigen::VectorXd sim = filter(dsp::irfft(Y, nfft)), meas = filter(rec.internal.row(i).transpose());
    const double ms = meas.segment(first, last - first).squaredNorm() / static_cast<double>(last - first);
    sum += (meas - sim).segment(first, last - first).squaredNorm() / ms;
  }
  return sum;
}

// Noise PSD of every channel (columns: interface 3, then internal) on every line, written
// out: the larger of the quantisation floor step^2 / (6 fs) (times omega^2 for the
// differentiated gyro) and the quiet window's Welch PSD averaged over the lines within half
// the smoothing width.
Eigen::MatrixXd noiseLevels(const SubstructureRecord& rec, const ObjectiveOptions& o, Eigen::Index nfft) {
  const double fs = rec.sampleRate, df = fs / static_cast<double>(nfft);
  const Eigen::Index nc = 3 + rec.internal.rows(), lines = nfft / 2 + 1;
  const Eigen::Index nb = std::llround(o.noiseBeginSeconds * fs), ne = std::llround(o.noiseEndSeconds * fs);
  const Eigen::VectorXd w = dsp::makeWindow(dsp::Window::Hann, o.segment);
  const Eigen::Index half = std::llround(o.noiseSmoothingHz / 2.0 / df);
  Eigen::MatrixXd out(lines, nc);
  for (Eigen::Index c = 0; c < nc; ++c) {
    Eigen::VectorXd welch = Eigen::VectorXd::Zero(lines);
    int segments = 0;
    for (Eigen::Index s = nb; s + o.segment <= ne; s += o.segment / 2, ++segments) {
      const Eigen::VectorXd x = c < 3 ? rec.interface.row(c).segment(s, o.segment).transpose()
                                      : rec.internal.row(c - 3).segment(s, o.segment).transpose();
      welch += dsp::rfft(x.cwiseProduct(w), nfft).cwiseAbs2();
    }
    welch *= 2.0 / (fs * w.squaredNorm() * segments);
    for (Eigen::Index k = 0; k < lines; ++k) {
      const double omega = 2 * std::numbers::pi * df * static_cast<double>(k);
      double q = rec.quantisationStep[c] * rec.quantisationStep[c] / (6.0 * fs);
      if (c == 2 && rec.gyroDifferentiated) q *= omega * omega;
      double sum = 0.0;
      int count = 0;
      for (Eigen::Index line = std::max<Eigen::Index>(1, k - half); line <= std::min<Eigen::Index>(lines - 1, k + half); ++line, ++count)
        sum += welch[line];
      out(k, c) = std::max(q, sum / count);
    }
  }
  return out;
}

// Eq. 3.5 with the noise weighting: the residual spectra of all outputs (both signals cut
// to the record) on each band line times G^-1, G G^H = diag(N_y) + T diag(N_a) T^H (Eigen's
// LLT), zero elsewhere, back to time, compared after skip_seconds and before the end trim,
// scaled by the outputs' mean of mean N_y,i / E[(a_i^meas)^2].
double weightedTimeDomainSum(const ReducedSubstructure& model, const SubstructureRecord& rec, const ObjectiveOptions& o,
                             const SubstructureParameters& p) {
  const Eigen::Index n = o.samples, nfft = nextPow2(2 * n), lines = nfft / 2, no = rec.internal.rows();
  const double fs = rec.sampleRate, df = fs / static_cast<double>(nfft);
  const Eigen::Index first = std::llround(o.skipSeconds * fs), last = n - std::llround(o.endTrimSeconds * fs);
  const Eigen::Index kLo = static_cast<Eigen::Index>(std::ceil(o.bandLowHz / df)),
                     kHi = static_cast<Eigen::Index>(std::floor(o.bandHighHz / df));
  const Eigen::MatrixXd N = noiseLevels(rec, o, nfft);
  Eigen::VectorXd omega(lines);
  for (Eigen::Index k = 1; k <= lines; ++k) omega[k - 1] = 2 * std::numbers::pi * df * static_cast<double>(k);
  std::vector<Eigen::MatrixXcd> T;
  model.transfer(p, omega, T);
  std::vector<Eigen::VectorXcd> X;
  for (int c = 0; c < 3; ++c) X.push_back(dsp::rfft(rec.interface.row(c).head(n).transpose(), nfft));
  auto bandOnly = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXcd Z = dsp::rfft(x.head(n), nfft);
    for (Eigen::Index k = 0; k < Z.size(); ++k)
      if (k < kLo || k > kHi) Z[k] = 0.0;
    return Z;
  };
  Eigen::MatrixXcd R(lines + 1, no);
  double scale = 0.0;
  for (Eigen::Index i = 0; i < no; ++i) {
    Eigen::VectorXcd Y = Eigen::VectorXcd::Zero(lines + 1);
    for (Eigen::Index k = 1; k <= lines; ++k)
      for (int c = 0; c < 3; ++c) Y[k] += T[static_cast<size_t>(k - 1)](i, c) * X[static_cast<size_t>(c)][k];
    const Eigen::VectorXcd meas = bandOnly(rec.internal.row(i).transpose());
    R.col(i) = meas - bandOnly(dsp::irfft(Y, nfft));
    const Eigen::VectorXd measBand = dsp::irfft(meas, nfft).segment(first, last - first);
    scale += N.col(3 + i).segment(kLo, kHi - kLo + 1).mean() / (measBand.squaredNorm() / static_cast<double>(last - first)) / no;
  }
  for (Eigen::Index k = kLo; k <= kHi; ++k) {
    const Eigen::MatrixXcd& Tk = T[static_cast<size_t>(k - 1)];
    Eigen::MatrixXcd C = Tk * N.row(k).head(3).transpose().cast<std::complex<double>>().asDiagonal() * Tk.adjoint();
    C.diagonal() += N.row(k).tail(no).transpose().cast<std::complex<double>>();
    R.row(k) = C.llt().matrixL().solve(R.row(k).transpose()).transpose();
  }
  double sum = 0.0;
  for (Eigen::Index i = 0; i < no; ++i) sum += scale * dsp::irfft(R.col(i), nfft).segment(first, last - first).squaredNorm();
  return sum;
}

// Eq. 4.1: Welch cross-spectral matrices of all channels (Hann segments, 50% overlap,
// zero-padded), Parzen-smoothed entry by entry, S_sim = T S_aa T^H per line. With
// `noise`, each channel's noiseLevels are taken off its auto-spectrum first.
double frequencyDomainSum(const ReducedSubstructure& model, const SubstructureRecord& rec, const ObjectiveOptions& o,
                          const SubstructureParameters& p, bool noise = false) {
  const double fs = rec.sampleRate, df = fs / static_cast<double>(o.nfft);
  const Eigen::Index n = o.samples, first = std::llround(o.skipSeconds * fs), no = rec.internal.rows(), nc = 3 + no;
  const Eigen::Index kLo = static_cast<Eigen::Index>(std::ceil(o.bandLowHz / df)),
                     kHi = static_cast<Eigen::Index>(std::floor(o.bandHighHz / df));
  const Eigen::Index a = kLo - o.parzenLines, b = kHi + o.parzenLines, m = b - a + 1;
  const Eigen::VectorXd w = dsp::makeWindow(dsp::Window::Hann, o.segment);
  std::vector<Eigen::MatrixXcd> S(static_cast<size_t>(m), Eigen::MatrixXcd::Zero(nc, nc));
  int segments = 0;
  for (Eigen::Index s = first; s + o.segment <= n; s += o.segment / 2, ++segments) {
    std::vector<Eigen::VectorXcd> X;
    for (Eigen::Index c = 0; c < nc; ++c) {
      const Eigen::VectorXd x = c < 3 ? rec.interface.row(c).segment(s, o.segment).transpose()
                                      : rec.internal.row(c - 3).segment(s, o.segment).transpose();
      X.push_back(dsp::rfft(x.cwiseProduct(w), o.nfft));
    }
    for (Eigen::Index k = 0; k < m; ++k)
      for (Eigen::Index r = 0; r < nc; ++r)
        for (Eigen::Index c = 0; c < nc; ++c)
          S[static_cast<size_t>(k)](r, c) += X[static_cast<size_t>(r)][a + k] * std::conj(X[static_cast<size_t>(c)][a + k]);
  }
  const double scale = 2.0 / (fs * w.squaredNorm() * segments);
  for (Eigen::Index r = 0; r < nc; ++r)
    for (Eigen::Index c = 0; c < nc; ++c) {
      Eigen::VectorXcd line(m);
      for (Eigen::Index k = 0; k < m; ++k) line[k] = S[static_cast<size_t>(k)](r, c);
      line = dsp::parzenSmooth(line, o.parzenLines) * scale;
      for (Eigen::Index k = 0; k < m; ++k) S[static_cast<size_t>(k)](r, c) = line[k];
    }
  Eigen::VectorXd omega(kHi - kLo + 1);
  for (Eigen::Index k = kLo; k <= kHi; ++k) omega[k - kLo] = 2 * std::numbers::pi * df * static_cast<double>(k);
  std::vector<Eigen::MatrixXcd> T;
  model.transfer(p, omega, T);
  Eigen::VectorXd ms(no);
  for (Eigen::Index i = 0; i < no; ++i) ms[i] = rec.internal.row(i).segment(first, n - first).squaredNorm() / static_cast<double>(n - first);
  double sum = 0.0;
  const Eigen::MatrixXd N = noise ? noiseLevels(rec, o, o.nfft) : Eigen::MatrixXd::Zero(o.nfft / 2 + 1, nc);
  for (Eigen::Index k = kLo; k <= kHi; ++k) {
    Eigen::MatrixXcd Sk = S[static_cast<size_t>(k - a)];
    for (Eigen::Index c = 0; c < nc; ++c) Sk(c, c) -= N(k, c);
    const Eigen::MatrixXcd& Tk = T[static_cast<size_t>(k - kLo)];
    const Eigen::MatrixXcd sim = Tk * Sk.topLeftCorner(3, 3) * Tk.adjoint();
    // With the noise, each term weighted by sqrt(sigma_ref^2 / sigma^2), sigma^2 = P_j v_l +
    // P_l v_j + v_j v_l: P the measured output PSD less N_y (at least 0), v_j = N_y,j +
    // sum_c |T_jc|^2 N_c, and sigma_ref^2 the same with N_y for v.
    auto weight = [&](Eigen::Index j, Eigen::Index l) {
      if (!noise) return 1.0;
      auto v = [&](Eigen::Index i) {
        double x = N(k, 3 + i);
        for (int ch = 0; ch < 3; ++ch) x += std::norm(Tk(i, ch)) * N(k, ch);
        return x;
      };
      const double pj = std::max(0.0, Sk(3 + j, 3 + j).real()), pl = std::max(0.0, Sk(3 + l, 3 + l).real());
      const double nj = N(k, 3 + j), nl = N(k, 3 + l);
      return std::sqrt((pj * nl + pl * nj + nj * nl) / (pj * v(l) + pl * v(j) + v(j) * v(l)));
    };
    for (Eigen::Index j = 0; j < no; ++j)
      for (Eigen::Index l = j; l < no; ++l)
        sum += std::abs(Sk(3 + j, 3 + l) - sim(j, l)) / std::sqrt(ms[j] * ms[l]) * weight(j, l);
  }
  return sum;
}

// A 5%-noise record that knows its channels' quantisation steps (the gyro's grows as
// omega^2), 8192 samples; the objectives fit the first 4096.
SubstructureRecord recordWithNoiseFloors() {
  const auto& c = lab();
  SyntheticRecordOptions so;
  so.seed = 13;
  so.samples = 8192;
  so.noisePercent = 5.0;
  SubstructureRecord rec = synthesizeRecord(c.model, c.s, 0, 0.428, c.internal, so);
  rec.quantisationStep.resize(5);
  for (Eigen::Index ch = 0; ch < 5; ++ch) {
    const Eigen::VectorXd x = ch < 3 ? rec.interface.row(ch).transpose() : rec.internal.row(ch - 3).transpose();
    rec.quantisationStep[ch] = 0.05 * std::sqrt(x.squaredNorm() / static_cast<double>(x.size()));
  }
  rec.quantisationStep[2] /= 2 * std::numbers::pi * 300.0;  // a step of angular velocity
  rec.gyroDifferentiated = true;
  return rec;
}

// The record's second half as the noise window. It is driven too, so the floor is far
// from a noise floor: the tests that use it check arithmetic, not physics.
ObjectiveOptions withSecondHalfAsNoiseWindow(const SubstructureRecord& rec) {
  ObjectiveOptions o;
  o.noiseBeginSeconds = 4096 / rec.sampleRate;
  o.noiseEndSeconds = 8192 / rec.sampleRate;
  return o;
}

const std::vector<SubstructureParameters>& parameterSets() {
  // The truth and points across the search bounds (half to double kr, no to high damping).
  static const std::vector<SubstructureParameters> sets{lab().truth, {275.0, 0.0, 0.0}, {1100.0, 20.0, 2e-5}, {700.0, 5.0, 1e-6}};
  return sets;
}

}  // namespace

TEST(ObjectiveReference, TimeDomainFitnessEqualsTheStraightforwardEq35) {
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord rec = c.record(11, 5.0);
  const ObjectiveOptions o;
  const TimeDomainObjective obj(model, rec, o);
  for (const SubstructureParameters& p : parameterSets()) {
    const double ref = timeDomainSum(model, rec, o, p), fast = 1.0 / obj.fitness(p) - o.c;
    std::cout << "[eq 3.5] kr " << p.supportKr << ": sum " << ref << ", relative difference " << std::abs(fast - ref) / ref << "\n";
    EXPECT_NEAR(fast, ref, 1e-11 * ref) << "kr " << p.supportKr << ", alpha " << p.alpha << ", beta " << p.beta;
  }
}

TEST(ObjectiveReference, NoiseWeightedTimeDomainFitnessEqualsTheStraightforwardWeightedEq35) {
  // The residual spectra whitened by their noise covariance diag(N_y) + T diag(N_a) T^H, N
  // from the record's quantisation steps and its second half; the physics is ErrorsInVariables.*.
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord rec = recordWithNoiseFloors();
  const ObjectiveOptions o = withSecondHalfAsNoiseWindow(rec);
  const TimeDomainObjective obj(model, rec, o);
  ASSERT_TRUE(obj.weighted());
  for (const SubstructureParameters& p : parameterSets()) {
    const double ref = weightedTimeDomainSum(model, rec, o, p), fast = 1.0 / obj.fitness(p) - o.c;
    std::cout << "[eq 3.5, noise-weighted] kr " << p.supportKr << ": sum " << ref << ", relative difference "
              << std::abs(fast - ref) / ref << " (unweighted " << timeDomainSum(model, rec, o, p) << ")\n";
    EXPECT_NEAR(fast, ref, 1e-11 * ref) << "kr " << p.supportKr << ", alpha " << p.alpha << ", beta " << p.beta;
  }
  // Without compensation, or without a known floor, the plain eq. 3.5.
  ObjectiveOptions off = o;
  off.compensateNoise = false;
  EXPECT_FALSE(TimeDomainObjective(model, rec, off).weighted());
  EXPECT_FALSE(TimeDomainObjective(model, c.record(11, 5.0), ObjectiveOptions{}).weighted());
}

TEST(ObjectiveReference, ATimeDomainBandFromZeroHertzLeavesDCOut) {
  // band_hz may start at 0; DC carries the channels' offsets, which the model does not
  // simulate, so the band starts at the first line either way (and the noise weight reads
  // the transfer on lines from the first, never before it).
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord rec = recordWithNoiseFloors();
  ObjectiveOptions fromZero = withSecondHalfAsNoiseWindow(rec), fromFirstLine = fromZero;
  fromZero.bandLowHz = 0.0;
  fromFirstLine.bandLowHz = 0.25 * rec.sampleRate / 8192.0;  // inside the first line (4096 samples padded to 8192)
  for (const bool weighted : {false, true}) {
    fromZero.compensateNoise = fromFirstLine.compensateNoise = weighted;
    const TimeDomainObjective a(model, rec, fromZero), b(model, rec, fromFirstLine);
    EXPECT_EQ(a.weighted(), weighted);
    EXPECT_EQ(a.fitness(c.truth), b.fitness(c.truth)) << (weighted ? "noise-weighted" : "plain");
  }
}

TEST(ObjectiveReference, FrequencyDomainFitnessEqualsTheStraightforwardEq41) {
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord rec = c.record(11, 5.0);
  const ObjectiveOptions o;
  const FrequencyDomainObjective obj(model, rec, o);
  for (const SubstructureParameters& p : parameterSets()) {
    const double ref = frequencyDomainSum(model, rec, o, p), fast = 1.0 / obj.fitness(p) - o.c;
    std::cout << "[eq 4.1] kr " << p.supportKr << ": sum " << ref << ", relative difference " << std::abs(fast - ref) / ref << "\n";
    EXPECT_NEAR(fast, ref, 1e-11 * ref) << "kr " << p.supportKr << ", alpha " << p.alpha << ", beta " << p.beta;
    // The residual vector behind the Ceres polish sums to the same.
    EXPECT_NEAR(obj.residuals(p).sum(), ref, 1e-11 * ref);
  }
}

TEST(ObjectiveReference, NoiseCompensatedFrequencyDomainFitnessEqualsTheStraightforwardEq41) {
  // Noise taken off: T (S_aa - N_a) T^H against S_yy - N_y, each term weighted by the
  // residual's noise, with N from the record's quantisation steps (the gyro's grows as
  // omega^2) and from a second stretch of it. That stretch is driven too, so N is far from
  // a noise floor: this checks the arithmetic; the physics is QuantisationFloor.* and
  // IdentifyNoiseOptions.* (tests/campaign/cli).
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord rec = recordWithNoiseFloors();
  const ObjectiveOptions o = withSecondHalfAsNoiseWindow(rec);
  const FrequencyDomainObjective obj(model, rec, o);
  ASSERT_TRUE(obj.weighted());
  for (const SubstructureParameters& p : parameterSets()) {
    const double ref = frequencyDomainSum(model, rec, o, p, true), fast = 1.0 / obj.fitness(p) - o.c;
    std::cout << "[eq 4.1, noise off] kr " << p.supportKr << ": sum " << ref << ", relative difference " << std::abs(fast - ref) / ref
              << " (without compensation " << frequencyDomainSum(model, rec, o, p) << ")\n";
    EXPECT_NEAR(fast, ref, 1e-11 * ref) << "kr " << p.supportKr << ", alpha " << p.alpha << ", beta " << p.beta;
    EXPECT_NEAR(obj.residuals(p).sum(), ref, 1e-11 * ref);
  }
}

TEST(ObjectiveReference, SimulatedAutoSpectraAreTheDiagonalOfTSaaTH) {
  // The plotted PSD goes through the same factor: its sum of |measured - simulated| with
  // the weights equals the diagonal part of the residual vector.
  const auto& c = lab();
  const ReducedSubstructure model(c.model, 0, 0.428, c.internal);
  const SubstructureRecord rec = c.record(12, 5.0);
  const FrequencyDomainObjective obj(model, rec, ObjectiveOptions{});
  const SubstructureParameters p{800.0, 2.0, 3e-6};
  const Eigen::MatrixXd sim = obj.simulatedPsd(p), meas = obj.measuredPsd();
  const Eigen::VectorXd r = obj.residuals(p);
  const Eigen::Index no = sim.rows(), pairs = no * (no + 1) / 2, L = sim.cols();
  ASSERT_EQ(r.size(), L * pairs);
  for (Eigen::Index j = 0, pair = 0; j < no; pair += no - j, ++j) {
    const double w = r[pair] / std::abs(meas(j, 0) - sim(j, 0));  // the pair's weight, from line 0
    for (Eigen::Index k = 0; k < L; k += 97) EXPECT_NEAR(r[k * pairs + pair], w * std::abs(meas(j, k) - sim(j, k)), 1e-9 * r[k * pairs + pair]);
  }
}
