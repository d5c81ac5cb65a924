#pragma once
// Synthetic impact records from the analytic free decay of SDOF/2DOF systems: each hit
// at time t_h adds, to channel c, sum_m shape(c, m) exp(-zeta_m w_m t) sin(w_dm t + phi_cm)
// for t >= t_h, plus white Gaussian noise of `noise` x the clean channel's peak.
#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

#include "calibration/impact/impact_record.h"
#include "core/util/rng.h"

namespace spud::test {

struct SynthMode {
  double fn = 0.0;    // Hz, natural (undamped) frequency
  double zeta = 0.0;  // damping ratio
};

inline cal::ImpactRecord decayRecord(Eigen::Index samples, double fs, const std::vector<double>& hitTimes,
                                     const std::vector<SynthMode>& modes, const Eigen::MatrixXd& shapes,
                                     const Eigen::MatrixXd& phases, double noise, std::uint64_t seed) {
  const Eigen::Index C = shapes.rows();
  cal::ImpactRecord r;
  r.source = "synthetic.csv";
  r.sampleRate = fs;
  r.responses = Eigen::MatrixXd::Zero(samples, C);
  for (double th : hitTimes)
    for (Eigen::Index i = 0; i < samples; ++i) {
      const double t = i / fs - th;
      if (t < 0.0) continue;
      for (std::size_t m = 0; m < modes.size(); ++m) {
        const double wn = 2.0 * std::numbers::pi * modes[m].fn, sig = modes[m].zeta * wn;
        const double wd = wn * std::sqrt(1.0 - modes[m].zeta * modes[m].zeta);
        for (Eigen::Index c = 0; c < C; ++c)
          r.responses(i, c) += shapes(c, m) * std::exp(-sig * t) * std::sin(wd * t + phases(c, m));
      }
    }
  Rng rng(seed);
  for (Eigen::Index c = 0; c < C; ++c) {
    const double peak = r.responses.col(c).cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < samples; ++i) r.responses(i, c) += noise * peak * rng.normal();
    r.channelNames.push_back("CH" + std::to_string(c + 1));
  }
  return r;
}

}  // namespace spud::test
