#include "calibration/impact/impact_analysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "calibration/impact/impact_windows.h"
#include "calibration/impact/peak_estimators.h"
#include "calibration/impact/sdof_fit.h"
#include "core/dsp/fft.h"
#include "core/util/error.h"

namespace spud::cal {
namespace {

struct HitSpectra {
  Eigen::MatrixXcd X;                 // lines x channels
  std::optional<Eigen::VectorXcd> F;  // force
};

double meanOf(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}
double stdOf(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = meanOf(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}
std::string num(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

bool ImpactOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (segmentSamples < 64) return fail("ImpactOptions::segmentSamples = " + std::to_string(segmentSamples) + " must be >= 64");
  if (zeroPadFactor < 1) return fail("ImpactOptions::zeroPadFactor must be >= 1");
  if (!(exponentialEnd > 0.0 && exponentialEnd <= 1.0)) return fail("ImpactOptions::exponentialEnd must be in (0, 1]");
  if (!(forceWindowDuration > 0.0) || !(forceWindowTaper >= 0.0))
    return fail("ImpactOptions::forceWindowDuration must be > 0 s and forceWindowTaper >= 0 s");
  if (!(minFrequency >= 0.0)) return fail("ImpactOptions::minFrequency must be >= 0 Hz");
  if (maxModes < 1) return fail("ImpactOptions::maxModes must be >= 1");
  if (!(peakThreshold > 0.0 && peakThreshold <= 1.0)) return fail("ImpactOptions::peakThreshold must be in (0, 1]");
  if (!(peakFloorRatio >= 1.0) || !(peakProminence >= 1.0))
    return fail("ImpactOptions::peakFloorRatio and peakProminence must be >= 1");
  return hits.IsValid(error);
}

ImpactSummary analyseImpacts(const std::vector<ImpactRecord>& records, const ImpactOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw InputError("impact options", why);
  if (records.empty()) throw InputError("impact", "no record given");
  ImpactSummary s;
  s.sampleRate = records.front().sampleRate;
  const double fs = s.sampleRate;
  const Eigen::Index seg = o.segmentSamples;
  const Eigen::Index nfft = dsp::fastFftLength(seg * o.zeroPadFactor);
  const Eigen::Index channels = records.front().responses.cols();
  const Eigen::Index pre = static_cast<Eigen::Index>(std::llround(o.hits.preTrigger * fs));
  s.resolution = fs / static_cast<double>(seg);
  s.lineSpacing = fs / static_cast<double>(nfft);
  const bool useExp = o.exponentialEnd < 1.0;
  s.exponentialTau = useExp ? exponentialTau(seg, pre, fs, o.exponentialEnd) : 0.0;
  bool allForce = true;

  std::vector<HitSpectra> spectra;
  for (std::size_t r = 0; r < records.size(); ++r) {
    const ImpactRecord& rec = records[r];
    const std::string where = rec.source.empty() ? "impact record " + std::to_string(r + 1) : rec.source;
    if (!(rec.sampleRate > 0.0)) throw InputError(where, "the sample rate must be positive");
    if (std::abs(rec.sampleRate - fs) > 1e-9 * fs)
      throw InputError(where, "sample rate " + num("%.6g", rec.sampleRate) + " Hz differs from the first record's " +
                                  num("%.6g", fs) + " Hz");
    if (rec.responses.cols() != channels || channels == 0)
      throw InputError(where, "has " + std::to_string(rec.responses.cols()) + " response channels, expected " +
                                  std::to_string(channels));
    if (rec.force && rec.force->size() != rec.responses.rows())
      throw InputError(where, "the force channel and the responses differ in length");
    if (rec.responses.rows() < seg / 2)
      throw InputError(where, "has " + std::to_string(rec.responses.rows()) + " samples, fewer than half a segment (" +
                                  std::to_string(seg) + ")");
    allForce = allForce && rec.force.has_value();
    const HitDetection det = rec.force ? detectHits(*rec.force, fs, seg, o.hits, where)
                                       : detectHits(rec.responses, fs, seg, o.hits, where);
    s.thresholds.push_back(det.threshold);
    for (const Hit& h : det.hits) {
      const Eigen::Index len = std::min(seg, rec.responses.rows() - h.start);
      if (len < seg / 2) {
        s.warnings.push_back(where + ": the hit at " + num("%.3f", h.trigger / fs) +
                             " s is too close to the end of the record for a segment; skipped");
        continue;
      }
      if (len < seg)
        s.warnings.push_back(where + ": the hit at " + num("%.3f", h.trigger / fs) + " s has only " +
                             std::to_string(len) + " samples to the end; the segment is zero-filled");
      const Eigen::Index trigInSeg = h.trigger - h.start;
      const Eigen::VectorXd wExp = useExp ? exponentialWindow(seg, trigInSeg, fs, s.exponentialTau)
                                          : Eigen::VectorXd::Ones(seg);
      HitSpectra hs;
      hs.X.resize(nfft / 2 + 1, channels);
      // The offset (sensor bias) is the mean before the trigger, or the segment's own
      // median when there is no pre-trigger to measure it on.
      auto prepare = [&](const Eigen::VectorXd& full, const Eigen::VectorXd& w) {
        Eigen::VectorXd x = Eigen::VectorXd::Zero(seg);
        x.head(len) = full.segment(h.start, len);
        double offset = 0.0;
        if (trigInSeg >= 4) offset = x.head(trigInSeg).mean();
        else {
          std::vector<double> v(x.data(), x.data() + len);
          std::nth_element(v.begin(), v.begin() + len / 2, v.end());
          offset = v[len / 2];
        }
        x.head(len).array() -= offset;
        return dsp::rfft(x.cwiseProduct(w), nfft);
      };
      for (Eigen::Index c = 0; c < channels; ++c) hs.X.col(c) = prepare(rec.responses.col(c), wExp);
      if (rec.force)
        hs.F = prepare(*rec.force, wExp.cwiseProduct(forceWindow(seg, trigInSeg, fs, o.forceWindowDuration,
                                                                 o.forceWindowTaper)));
      spectra.push_back(std::move(hs));
      s.hits.emplace_back(static_cast<int>(r), h);
    }
  }
  if (spectra.empty()) throw InputError("impact", "no hit leaves a full analysis segment");
  const int nh = static_cast<int>(spectra.size());
  if (nh == 1)
    s.warnings.push_back("one hit only: the frequency uncertainty is the fit's own standard error, which on "
                         "zero-padded lines is optimistic; record several hits");

  s.frequency = dsp::rfftFrequencies(nfft, fs);
  s.averagedPower = Eigen::VectorXd::Zero(nfft / 2 + 1);
  for (const auto& hs : spectra) s.averagedPower += hs.X.cwiseAbs2().rowwise().sum();
  s.averagedPower /= static_cast<double>(nh * channels);

  const double df = s.lineSpacing;
  const double fMax = o.maxFrequency > 0.0 ? o.maxFrequency : 0.45 * fs;
  const Eigen::Index sep = 2 * o.zeroPadFactor;
  PeakSearch ps;
  ps.kMin = static_cast<Eigen::Index>(std::ceil(o.minFrequency / df));
  ps.kMax = static_cast<Eigen::Index>(fMax / df);
  ps.separation = sep;
  ps.relative = o.peakThreshold;
  ps.floorRatio = o.peakFloorRatio;
  ps.prominence = o.peakProminence;
  ps.maxPeaks = o.maxModes;
  std::vector<Eigen::Index> peaks;
  if (o.peakHintsHz.empty()) {
    peaks = findPeaks(s.averagedPower, ps);
  } else {
    for (double h : o.peakHintsHz) {
      if (!(h > 0.0 && h < 0.5 * fs))
        throw InputError("impact peak hints", "a picked peak at " + num("%.6g", h) + " Hz is outside 0 .. " + num("%.6g", 0.5 * fs) + " Hz");
      const Eigen::Index w = std::max<Eigen::Index>(3 * o.zeroPadFactor, static_cast<Eigen::Index>(std::lround(0.02 * h / df)));
      const Eigen::Index c = static_cast<Eigen::Index>(std::lround(h / df));
      const Eigen::Index lo = std::max<Eigen::Index>(1, c - w), hi = std::min<Eigen::Index>(s.averagedPower.size() - 2, c + w);
      Eigen::Index best = lo;
      for (Eigen::Index k = lo; k <= hi; ++k)
        if (s.averagedPower[k] > s.averagedPower[best]) best = k;
      if (std::find(peaks.begin(), peaks.end(), best) == peaks.end()) peaks.push_back(best);
    }
  }
  if (peaks.empty())
    throw NumericalError("impact: the averaged spectrum has no peak between " + num("%.3g", o.minFrequency) + " and " +
                         num("%.3g", fMax) + " Hz standing " + num("%.3g", o.peakFloorRatio) +
                         " x above its noise floor");
  std::vector<Eigen::Index> sorted = peaks;
  std::sort(sorted.begin(), sorted.end());

  for (std::size_t m = 0; m < sorted.size(); ++m) {
    const Eigen::Index k = sorted[m];
    ModeEstimate e;
    e.quadraticFrequency = quadraticPeak(s.averagedPower, k, df);
    const double zhpRaw = halfPowerDamping(s.averagedPower, k, df);
    const double corr = useExp ? exponentialDampingCorrection(s.exponentialTau, e.quadraticFrequency) : 0.0;
    if (zhpRaw > 0.0) e.halfPowerDampingRatio = zhpRaw - corr;
    // Fit band: three half-power half-widths of the (windowed) peak, at least three
    // resolution bins, never past halfway to a neighbouring peak.
    double half = std::max(3.0 * std::max(zhpRaw, 0.0) * e.quadraticFrequency, 3.0 * s.resolution);
    if (m > 0) half = std::min(half, 0.5 * (k - sorted[m - 1]) * df);
    if (m + 1 < sorted.size()) half = std::min(half, 0.5 * (sorted[m + 1] - k) * df);
    const Eigen::Index hw = std::max<Eigen::Index>(3, static_cast<Eigen::Index>(half / df));
    SdofFitOptions fo;
    fo.sampleRate = fs;
    fo.df = df;
    fo.kLow = std::max<Eigen::Index>(1, k - hw);
    fo.kHigh = std::min<Eigen::Index>(s.averagedPower.size() - 2, k + hw);
    fo.fInit = e.quadraticFrequency;
    fo.zetaInit = zhpRaw > 0.0 ? zhpRaw : 0.02;
    fo.zeroPadFactor = o.zeroPadFactor;

    std::vector<double> jac;
    double fitSe2 = 0.0, fitDampingSe2 = 0.0;
    int failed = 0;
    for (const auto& hs : spectra) {
      double wsum = 0.0, fsum = 0.0, zsum = 0.0, se2 = 0.0, zse2 = 0.0;
      for (Eigen::Index c = 0; c < channels; ++c) {
        const Eigen::VectorXcd& X = hs.X.col(c);
        Eigen::Index kk = k;
        for (Eigen::Index j = std::max<Eigen::Index>(1, k - o.zeroPadFactor); j <= std::min<Eigen::Index>(X.size() - 2, k + o.zeroPadFactor); ++j)
          if (std::abs(X[j]) > std::abs(X[kk])) kk = j;
        jac.push_back(jacobsenPeak(X, kk, df));
        const SdofFitSummary f = fitSdofSpectrum(X, fo);
        if (!f.converged || f.naturalFrequency <= fo.kLow * df || f.naturalFrequency >= fo.kHigh * df) {
          ++failed;
          continue;
        }
        // Weight channels by the mode's power in them: a channel near a node of the
        // mode sees mostly noise and its fit should count little.
        const double w = f.amplitude * f.amplitude;
        wsum += w;
        fsum += w * f.naturalFrequency;
        zsum += w * (f.dampingRatio - (useExp ? exponentialDampingCorrection(s.exponentialTau, f.naturalFrequency) : 0.0));
        se2 += w * w * f.frequencyStdError * f.frequencyStdError;
        zse2 += w * w * f.dampingStdError * f.dampingStdError;
      }
      if (wsum <= 0.0) continue;
      e.perHitFrequency.push_back(fsum / wsum);
      e.perHitDamping.push_back(zsum / wsum);
      fitSe2 += se2 / (wsum * wsum);
      fitDampingSe2 += zse2 / (wsum * wsum);
    }
    if (failed > 0)
      s.warnings.push_back("mode near " + num("%.3f", e.quadraticFrequency) + " Hz: the single-mode fit failed on " +
                           std::to_string(failed) + " hit/channel spectra");
    e.jacobsenFrequency = meanOf(jac);
    if (e.perHitFrequency.empty()) {
      s.warnings.push_back("mode near " + num("%.3f", e.quadraticFrequency) +
                           " Hz: no fit converged; the log-parabola peak is reported without uncertainty");
      e.frequency = e.quadraticFrequency;
      e.dampingRatio = e.halfPowerDampingRatio;
    } else {
      const double n = static_cast<double>(e.perHitFrequency.size());
      e.frequency = meanOf(e.perHitFrequency);
      e.spread = stdOf(e.perHitFrequency);
      e.uncertainty = n >= 2 ? e.spread / std::sqrt(n) : std::sqrt(fitSe2);
      e.dampingRatio = meanOf(e.perHitDamping);
      e.dampingUncertainty = n >= 2 ? stdOf(e.perHitDamping) / std::sqrt(n) : std::sqrt(fitDampingSe2);
    }
    if (e.dampingRatio <= 0.0)
      s.warnings.push_back("mode near " + num("%.3f", e.frequency) +
                           " Hz: the damping is below what the exponential window adds and cannot be resolved");
    s.modes.push_back(std::move(e));
  }

  if (allForce) {
    std::vector<Eigen::VectorXcd> F;
    std::vector<Eigen::MatrixXcd> X;
    for (const auto& hs : spectra) {
      F.push_back(*hs.F);
      X.push_back(hs.X);
    }
    s.frf = estimateFrf(F, X, s.frequency);
    if (nh == 1) s.warnings.push_back("one hit only: the coherence is 1 by construction and says nothing");
  }
  return s;
}

}  // namespace spud::cal
