#include "core/identification/synthetic_record.h"

#include <numbers>

#include "core/analysis/frequency_response.h"
#include "core/dsp/fft.h"
#include "core/dsp/random_signal.h"
#include "core/hydro/wave_loading.h"
#include "core/util/rng.h"

namespace spud::ident {
namespace {

// The interface node's three accelerations, then the internal outputs.
std::vector<OutputSpec> withInterfaceOutputs(int leg, double h, const std::vector<OutputSpec>& internal) {
  const Location at = Location::onLeg(leg, h);
  std::vector<OutputSpec> outs = {outputForQuantity("acceleration_x", at, "interface"),
                                  outputForQuantity("acceleration_y", at, "interface"),
                                  outputForQuantity("angular_acceleration", at, "interface")};
  outs.insert(outs.end(), internal.begin(), internal.end());
  return outs;
}

// Adds white Gaussian noise of `percent` % of each row's clean RMS; returns each row's noise RMS.
Eigen::VectorXd addWhiteNoise(Eigen::MatrixXd& y, double percent, Rng& rng) {
  Eigen::VectorXd sigma = Eigen::VectorXd::Zero(y.rows());
  if (percent <= 0.0) return sigma;
  for (Eigen::Index i = 0; i < y.rows(); ++i) {
    sigma[i] = percent / 100.0 * std::sqrt(y.row(i).squaredNorm() / static_cast<double>(y.cols()));
    for (Eigen::Index k = 0; k < y.cols(); ++k) y(i, k) += sigma[i] * rng.normal();
  }
  return sigma;
}

// The `outputs` responses H(w) P(w) to the rows of `loads` (inputs x samples at fs), by the
// exact transfer functions on a spectrum zero-padded to at least twice the length (linear,
// not circular, convolution), DC removed; samples pre .. pre + samples - 1 of them.
Eigen::MatrixXd responses(const ModalTransfer& H, Eigen::Index outputs, const Eigen::MatrixXd& loads, double fs, Eigen::Index pre,
                          Eigen::Index samples) {
  const Eigen::Index nfft = dsp::nextPowerOfTwo(2 * loads.cols());
  Eigen::MatrixXcd F(loads.rows(), nfft / 2 + 1);
  for (Eigen::Index j = 0; j < loads.rows(); ++j) F.row(j) = dsp::rfft(loads.row(j).transpose(), nfft).transpose();
  Eigen::MatrixXcd Y = Eigen::MatrixXcd::Zero(outputs, F.cols());
  for (Eigen::Index k = 1; k < F.cols(); ++k)
    Y.col(k) = H.at(2 * std::numbers::pi * fs * static_cast<double>(k) / static_cast<double>(nfft)) * F.col(k);
  Eigen::MatrixXd out(outputs, samples);
  for (Eigen::Index i = 0; i < Y.rows(); ++i) out.row(i) = dsp::irfft(Y.row(i).transpose(), nfft).segment(pre, samples).transpose();
  return out;
}

}  // namespace

SubstructureRecord synthesizeRecord(const FrameModel& model, const StructuralMatrices& s, int leg, double h,
                                    const std::vector<OutputSpec>& internal, const SyntheticRecordOptions& o) {
  const std::vector<OutputSpec> outs = withInterfaceOutputs(leg, h, internal);
  const Eigen::VectorXd b = forcePattern(model, Location::hull());
  const ModalTransfer H(model, s, outs, b);
  const Eigen::Index total = o.preSamples + o.samples;
  const Eigen::VectorXd force = o.forceRms * dsp::bandLimitedNoise(total, o.sampleRate, o.forceLowHz, o.forceHighHz, o.seed);
  Eigen::MatrixXd y = responses(H, static_cast<Eigen::Index>(outs.size()), force.transpose(), o.sampleRate, o.preSamples, o.samples);
  Rng rng(o.seed * 7777 + 13);
  addWhiteNoise(y, o.noisePercent, rng);
  SubstructureRecord r;
  r.label = "synthetic seed " + std::to_string(o.seed);
  r.sampleRate = o.sampleRate;
  r.interface = y.topRows(3);
  r.internal = y.bottomRows(y.rows() - 3);
  r.force = force.segment(o.preSamples, o.samples);
  return r;
}

SubstructureRecord synthesizeWaveRecord(const FrameModel& model, const StructuralMatrices& s, const hydro::SeaState& sea, int leg,
                                        double h, const std::vector<OutputSpec>& internal, const WaveRecordOptions& o) {
  const std::vector<OutputSpec> outs = withInterfaceOutputs(leg, h, internal);
  const Eigen::Index total = o.preSamples + o.samples;
  hydro::WaveRecord w = hydro::WaveLoading(model, sea).simulate(1.0 / o.sampleRate, total, o.seed);
  for (const FrameNode& n : model.nodes())  // lumped: no nodal moments
    for (const DofTerm& t : n.dof[2]) w.P.row(t.dof).setZero();
  std::vector<Eigen::Index> loaded;
  for (Eigen::Index d = 0; d < w.P.rows(); ++d)
    if (w.P.row(d).cwiseAbs().maxCoeff() > 0.0) loaded.push_back(d);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(w.P.rows(), static_cast<Eigen::Index>(loaded.size()));
  Eigen::MatrixXd loads(static_cast<Eigen::Index>(loaded.size()), total);
  for (size_t j = 0; j < loaded.size(); ++j) {
    B(loaded[j], static_cast<Eigen::Index>(j)) = 1.0;
    loads.row(static_cast<Eigen::Index>(j)) = w.P.row(loaded[j]);
  }
  Eigen::MatrixXd y = responses(ModalTransfer(model, s, outs, B), static_cast<Eigen::Index>(outs.size()), loads, o.sampleRate, o.preSamples, o.samples);
  SubstructureRecord r;
  r.label = "wave seed " + std::to_string(o.seed);
  r.sampleRate = o.sampleRate;
  Rng rng(o.seed * 7919 + 17);
  r.whiteNoiseRms = addWhiteNoise(y, o.noisePercent, rng);
  r.interface = y.topRows(3);
  r.internal = y.bottomRows(y.rows() - 3);
  return r;
}

}  // namespace spud::ident
