#include "core/identification/synthetic_record.h"

#include <numbers>

#include "core/analysis/frequency_response.h"
#include "core/dsp/fft.h"
#include "core/dsp/random_signal.h"
#include "core/util/rng.h"

namespace spud::ident {

SubstructureRecord synthesizeRecord(const FrameModel& model, const StructuralMatrices& s, int leg, double h,
                                    const std::vector<OutputSpec>& internal, const SyntheticRecordOptions& o) {
  const Location at = Location::onLeg(leg, h);
  std::vector<OutputSpec> outs = {outputForQuantity("acceleration_x", at, "interface"),
                                  outputForQuantity("acceleration_y", at, "interface"),
                                  outputForQuantity("angular_acceleration", at, "interface")};
  outs.insert(outs.end(), internal.begin(), internal.end());
  const Eigen::VectorXd b = forcePattern(model, Location::hull());
  const ModalTransfer H(model, s, outs, b);
  const Eigen::Index total = o.preSamples + o.samples;
  const Eigen::VectorXd force = o.forceRms * dsp::bandLimitedNoise(total, o.sampleRate, o.forceLowHz, o.forceHighHz, o.seed);
  Eigen::Index nfft = 1;
  while (nfft < 2 * total) nfft <<= 1;
  const Eigen::VectorXcd F = dsp::rfft(force, nfft);
  Eigen::MatrixXcd Y(outs.size(), F.size());
  for (Eigen::Index k = 0; k < F.size(); ++k) {
    const double w = 2 * std::numbers::pi * o.sampleRate * static_cast<double>(k) / static_cast<double>(nfft);
    Y.col(k) = (k == 0 ? Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(outs.size())) : Eigen::VectorXcd(H.at(w).col(0))) * F[k];
  }
  Eigen::MatrixXd y(outs.size(), o.samples);
  for (Eigen::Index i = 0; i < Y.rows(); ++i) y.row(i) = dsp::irfft(Y.row(i).transpose(), nfft).segment(o.preSamples, o.samples).transpose();
  if (o.noisePercent > 0.0) {
    Rng rng(o.seed * 7777 + 13);
    for (Eigen::Index i = 0; i < y.rows(); ++i) {
      const double sigma = o.noisePercent / 100.0 * std::sqrt(y.row(i).squaredNorm() / static_cast<double>(y.cols()));
      for (Eigen::Index k = 0; k < y.cols(); ++k) y(i, k) += sigma * rng.normal();
    }
  }
  SubstructureRecord r;
  r.label = "synthetic seed " + std::to_string(o.seed);
  r.sampleRate = o.sampleRate;
  r.interface = y.topRows(3);
  r.internal = y.bottomRows(y.rows() - 3);
  r.force = force.segment(o.preSamples, o.samples);
  return r;
}

}  // namespace spud::ident
