#include "calibration/impact/hit_detection.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/util/error.h"

namespace spud::cal {
namespace {

double medianOf(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + m, v.end());
  return v[m];
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

bool HitDetectionOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = m;
    return false;
  };
  if (!std::isfinite(threshold)) return fail("HitDetectionOptions::threshold must be finite");
  if (!(thresholdFactor > 0.0)) return fail("HitDetectionOptions::thresholdFactor must be positive");
  if (!(preTrigger >= 0.0)) return fail("HitDetectionOptions::preTrigger must be >= 0 s");
  return true;
}

Eigen::VectorXd triggerSignal(const Eigen::Ref<const Eigen::MatrixXd>& x) {
  Eigen::VectorXd env = Eigen::VectorXd::Zero(x.rows());
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    const double med = medianOf(std::vector<double>(x.col(c).data(), x.col(c).data() + x.rows()));
    env = env.cwiseMax((x.col(c).array() - med).abs().matrix());
  }
  return env;
}

HitDetection detectHits(const Eigen::Ref<const Eigen::MatrixXd>& traces, double fs, Eigen::Index segment,
                        const HitDetectionOptions& o, const std::string& where) {
  std::string why;
  if (!o.IsValid(&why)) throw InputError(where, why);
  if (!(fs > 0.0)) throw InputError(where, "the sample rate must be positive");
  const Eigen::Index n = traces.rows();
  if (n < 16 || traces.cols() < 1) throw InputError(where, "the record has only " + std::to_string(n) + " samples");
  const Eigen::VectorXd a = triggerSignal(traces);

  HitDetection d;
  const Eigen::Index block = std::max<Eigen::Index>(16, static_cast<Eigen::Index>(0.05 * fs));
  std::vector<double> rms;
  for (Eigen::Index b = 0; b + block <= n; b += block) rms.push_back(std::sqrt(a.segment(b, block).squaredNorm() / block));
  std::sort(rms.begin(), rms.end());
  d.noiseRms = rms.empty() ? 0.0 : rms[rms.size() / 10];
  const double amax = a.maxCoeff();
  // A noise-free record (synthetic) has no floor: fall back to a fraction of its peak.
  d.threshold = o.threshold > 0.0 ? o.threshold : (d.noiseRms > 0.0 ? o.thresholdFactor * d.noiseRms : 0.05 * amax);

  const Eigen::Index pre = static_cast<Eigen::Index>(std::llround(o.preTrigger * fs));
  const Eigen::Index hold = o.holdoff < 0.0 ? segment : static_cast<Eigen::Index>(std::llround(o.holdoff * fs));
  for (Eigen::Index i = 0; i < n; ++i) {
    if (a[i] < d.threshold || !(d.threshold > 0.0)) continue;
    Hit h;
    h.trigger = i;
    h.start = std::max<Eigen::Index>(0, i - pre);
    const Eigen::Index len = std::min(segment, n - h.start);
    h.peak = a.segment(h.start, len).maxCoeff();
    d.hits.push_back(h);
    i += std::max<Eigen::Index>(hold, 1) - 1;
  }
  if (d.hits.empty()) {
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "no hit found: the largest |signal| %.4g stays below the trigger threshold %.4g (%s); "
                  "check the channel or give a lower threshold",
                  amax, d.threshold,
                  o.threshold > 0.0 ? "given" : (num(o.thresholdFactor) + " x noise RMS").c_str());
    throw InputError(where, buf);
  }
  return d;
}

}  // namespace spud::cal
