#pragma once
// The dynamic-stage residual of the diagnosis: what the substructure model cannot explain
// in one shaker record, measured against an instrument outside the substructure (the
// hull force). The model predicts the measured internal accelerations from the measured
// interface accelerations with exact transfer functions on the zero-padded record
// spectrum; the residual r = y - y_sim is then cross-correlated with the force by Welch
// averaging. Measurement noise on any substructure channel is uncorrelated with the
// force, so E[S_rf] = 0 when the model is right, whatever the noise (the errors-in-
// variables trap of issue 6 does not bias it), and Var(S_rf) = S_rr S_ff / n_eff gives
// the noise floor from the data themselves (residualNoise below).
#include <Eigen/Core>
#include <complex>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "core/identification/record.h"
#include "core/identification/reduced_substructure.h"

namespace spud::diag {

struct ResidualOptions {
  double skipSeconds = 0.4;     // start excluded (unknown initial state)
  double endTrimSeconds = 0.05; // end excluded (band-limited reconstruction rings there)
  Eigen::Index segment = 256;   // Welch segment (Hann, 50% overlap)
};

// The prediction of one record's measured outputs. `gain(row, omega)`: the channel's own
// dynamics, measured = gain * true; rows 0..2 are the interface inputs, 3.. the outputs.
struct DynamicPrediction {
  const ident::ReducedSubstructure* model = nullptr;
  ident::SubstructureParameters parameters;
  std::function<std::complex<double>(int row, double omega)> gain;  // empty: 1
  bool predictNoise = false;  // fill ResidualSpectra::Snn
  bool crossSpectra = false;  // fill ResidualSpectra::Crr (the gap's z; the fits do not need it)
};

// Welch spectra of the residual over a band (the residual is band-limited to it).
struct ResidualSpectra {
  Eigen::VectorXd freqHz;  // Welch lines inside the band
  Eigen::MatrixXcd Srf;    // outputs x lines: residual x instrument
  Eigen::MatrixXcd Syf;    // measured output x instrument
  Eigen::MatrixXd Srr, Syy, Sss;  // residual, measured and simulated auto-PSD
  std::vector<Eigen::MatrixXcd> Crr;  // per line, when asked: the residual's cross-PSD, outputs x outputs
  Eigen::VectorXd Sff;
  // outputs x lines, when the prediction asks for it: the residual's noise PSD that the
  // channels' own noise gives through the model, S_n,y + sum_c |T_c g_y / g_c|^2 S_n,c
  // (each channel's level from band()).
  Eigen::MatrixXd Snn;
  double nEff = 1.0;       // equivalent number of independent averages
};

// The noise part of |S_rf|^2 on one output and line: E|S_rf|^2 = |S_rf,true|^2 +
// S_rr S_ff / n_eff, and (S_rr S_ff - |S_rf|^2) / (n_eff - 1) estimates that second term
// without bias under no model error. Model error is driven by the force, so it is coherent
// with it and leaves this estimate alone: a wrong model does not raise its own floor, and
// a baseline far off (heavily damped, on a bound) does not lower the floor the others are
// measured against. Floored at 1% of S_rr S_ff / (n_eff - 1), where the residual is nearly
// all model error.
inline double residualNoise(const ResidualSpectra& s, Eigen::Index j, Eigen::Index i) {
  const double all = s.Srr(j, i) * s.Sff[i];
  return std::max(all - std::norm(s.Srf(j, i)), 0.01 * all) / std::max(s.nEff - 1.0, 1.0);
}

// The noise statistic of one Welch line: T^2 = s^H C^-1 s, with s = S_rf over the outputs
// and C the covariance of its noise, (S_rr S_ff - s s^H) / (n_eff - 1) from the residual's
// cross-PSD (what is incoherent with the force, as residualNoise), plus `modelForm` (the
// baseline's discretisation, one per output; may be empty) on the diagonal. The outputs'
// noise is shared: every output is simulated from the same three noisy interface signals
// (the identification's time-domain residuals of the rig's two accelerometers correlate at
// 0.977 at the truth), so summing |S_rf|^2 / N per output counts that noise J times. Without model error and model-form floor,
// T^2 is complex Hotelling with m = n_eff - 1: see hotellingMoments.
double whitenedLine(const ResidualSpectra& s, Eigen::Index i, const Eigen::VectorXd& modelForm);

// Hann at 50% overlap: the noise of adjacent Welch lines correlates by -2/3, of the next
// by 1/6, and |rho|^2 is the correlation of their powers: a sum over lines has this many
// times the variance of independent ones.
inline constexpr double kHannLineVarianceFactor = 1.0 + 2.0 * (4.0 / 9.0 + 1.0 / 36.0);

// Mean and variance of one line's T^2 under no model error: (m - J + 1) / (m J) T^2 is
// F(2J, 2(m - J + 1)) for J outputs (complex Hotelling). The variance includes
// kHannLineVarianceFactor.
struct LineMoments {
  double mean = 0.0, variance = 0.0;
};
LineMoments hotellingMoments(Eigen::Index outputs, double nEff);

class InstrumentResidual {
 public:
  // Throws InputError naming the record when it has no instrument or is too short.
  InstrumentResidual(const ident::SubstructureRecord& rec, const ResidualOptions& o);

  ResidualSpectra spectra(const DynamicPrediction& m, double loHz, double hiHz) const;
  double sampleRate() const { return fs_; }
  // The shortest lag at which the circular model's wrap reaches a kept sample, s: the
  // prediction is the linear response to the record only for a substructure whose
  // response has decayed by then.
  double wrapSeconds() const { return static_cast<double>(nfft_ - n_ + first_) / fs_; }
  Eigen::Index outputs() const { return Y_.rows(); }
  const std::string& label() const { return label_; }

 private:

  // What a band's spectra share for every model, made once per band: the windowed segment
  // spectra of the measured outputs band-limited to lines k0..k1 (W/2+1 x
  // segments*outputs), and each channel's noise level, the median over the band's Welch
  // lines of its force-incoherent PSD, S_cc - |S_cf|^2 / S_ff, per unit of its shape
  // (white; omega^2 for a differentiated gyro). Every channel is driven by the one force,
  // so what is incoherent with it is noise; the median passes over the resonance's lines,
  // where the Welch resolution makes signal look incoherent. The candidates' threads share
  // the record, hence the lock.
  struct Band {
    Eigen::MatrixXcd outputSegments;
    Eigen::VectorXd noiseLevel;  // interface 3, then outputs
  };
  std::shared_ptr<const Band> band(Eigen::Index k0, Eigen::Index k1, const std::vector<Eigen::Index>& lines) const;
  // Welch lines inside [loHz, hiHz], one line clear of its edges when band-limited.
  std::vector<Eigen::Index> welchLines(double loHz, double hiHz) const;
  // Hann at 50% overlap: adjacent segments correlate by 0.167 in the variance.
  double averages() const { return static_cast<double>(starts_.size()) / (1.0 + 2.0 * 0.167 * 0.167); }
  double noiseShape(Eigen::Index channel, double omega) const { return channel == 2 && gyroDifferentiated_ ? omega * omega : 1.0; }

  std::string label_;
  double fs_ = 0.0;
  bool gyroDifferentiated_ = false;
  Eigen::Index n_ = 0, nfft_ = 0, first_ = 0, last_ = 0;
  Eigen::MatrixXcd A_, Y_;           // record spectra (zero-padded)
  Eigen::VectorXd window_;
  std::vector<Eigen::Index> starts_;  // Welch segment starts
  Eigen::MatrixXcd F_;                // instrument segment spectra: lines x segments
  double scale_ = 0.0;                // one-sided PSD scale
  std::unique_ptr<std::mutex> cacheMutex_ = std::make_unique<std::mutex>();  // held by pointer: records are moved into vectors
  mutable std::map<std::pair<Eigen::Index, Eigen::Index>, std::shared_ptr<const Band>> bandCache_;
};

}  // namespace spud::diag
