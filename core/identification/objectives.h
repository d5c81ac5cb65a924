#pragma once
// The identification objectives (thesis eqs. 3.5 and 4.1), evaluated with the reduced
// substructure's exact transfer functions on a zero-padded spectrum: the sampled
// interface signals are treated as band-limited, so the forward model carries no
// time-step error (a plain Newmark at the records' 0.5 ms step lowers the ~500 Hz mode by
// ~20% and biases support_kr; see ident_objectives_test).
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "core/identification/record.h"
#include "core/identification/reduced_substructure.h"

namespace spud::dsp {
class RealFftWorkspace;
}

namespace spud::ident {

struct ObjectiveOptions {
  double bandLowHz = 200.0, bandHighHz = 500.0;
  Eigen::Index samples = 4096;  // record samples used (from the start)
  double skipSeconds = 0.4;     // start excluded from the time-domain fitness (unknown initial state)
  double endTrimSeconds = 0.05; // end excluded: the zero-phase band filter rings there
  double c = 1e-6;              // small constant of eqs. 3.5 / 4.1 against singularity
  // Frequency domain: segments of `segment` samples (Hann), zero-padded to `nfft`,
  // averaged over the record after `skipSeconds`, Parzen-smoothed over `parzenLines`.
  Eigen::Index segment = 2048, nfft = 16384;
  int parzenLines = 8;
  // Frequency domain against errors in variables (issue 6, trap 3): fit the cross-spectra
  // with the hull force, S_yf = T S_af, instead of S_yy = T S_aa T^H. Noise on the
  // interface and internal channels that is uncorrelated with the force drops out in
  // expectation. Needs the record's force channel.
  bool instrumentalVariable = false;
  // Against errors in variables (issue 6, trap 3), both domains, from each channel's noise
  // PSD N_c. N_c on each line is the largest of the channel's quantisation floor
  // (step^2 / (6 fs), times omega^2 for the differentiated gyro, where
  // SubstructureRecord::quantisationStep knows the steps), the white noise the record
  // declares (SubstructureRecord::whiteNoiseRms: 2 sigma^2 / fs) and, when a quiet window is
  // given, its PSD there, smoothed over noiseSmoothingHz. Assumes each channel's noise is its own
  // (independent sensors and scope channels) and stationary.
  // - Frequency domain, PSD form: the noise is taken off in expectation,
  //   E[S_yy] = T (E[S_aa] - N_a) T^H + N_y, so the model is T S_aa T^H - T N_a T^H and the
  //   measurement S_yy - N_y. Without it, the input noise amplified by the resonance of T is
  //   answered with more damping. That removes the bias of the mean, not of the spread: the
  //   estimate's scatter still grows with |T|^2 N_a, and the |.| of eq. 4.1 counts it. So
  //   each term is also weighted by the residual's noise (FrequencyDomainObjective).
  // - Time domain: the outputs' residual spectra are whitened on each line by
  //   C = diag(N_y) + T diag(N_a) T^H, the covariance of the residual that noise alone leaves
  //   at the true parameters (TimeDomainObjective::residuals).
  bool compensateNoise = true;
  // A stretch of each record with the shaker off, [noiseBeginSeconds, noiseEndSeconds) from
  // the record's first sample (as skip_seconds); none while noiseEndSeconds <= noiseBeginSeconds.
  double noiseBeginSeconds = 0.0, noiseEndSeconds = 0.0;
  double noiseSmoothingHz = 25.0;
  bool hasNoiseWindow() const { return noiseEndSeconds > noiseBeginSeconds; }
};

// Time domain, eq. 3.5: fitness = 1 / (c + sum_i sum_j (a_ij^meas - a_ij^sim)^2 / E[(a_i^meas)^2])
// with both signals passed through the same band filter.
//
// With noise compensation (and a noise floor known for the record), the residual
// a^meas - a^sim is whitened on every band line before it goes back to time: the outputs'
// residual spectra e times G^-1, G G^H = C = diag(N_y) + T diag(N_a) T^H (ObjectiveOptions::
// compensateNoise), all outputs then scaled alike by the mean over the outputs of
// mean N_y,i / E[(a_i^meas)^2]. Why: the simulation from noisy interface signals carries the
// input noise through T, and eq. 3.5 counts that share, which grows with the resonance, as
// misfit, so the plain fit lowers the resonance (more damping, a shifted support_kr: 3.3%
// per record at 5% noise). Whitened, the noise's share has the same expected energy whatever
// the parameters, so the minimum in expectation lies at the truth; this is the weighted
// output error of errors-in-variables identification, e^H C^-1 e per line. The whole C, not
// its diagonal: every output is simulated from the same interface signals, so their
// residuals share that noise (correlation 0.98 between the rig's two accelerometers at the
// truth, ErrorsInVariables.WhitenedResidualsOfTheOutputsAreUncorrelatedAtTheTruth), and a
// weight per output counted it once per output. On the prototype study the whole C took the
// mean error from 5.22% to 4.43% at 5% noise (docs/studies/prototype-numerical-study.md).
class TimeDomainObjective {
 public:
  TimeDomainObjective(const ReducedSubstructure& model, const SubstructureRecord& rec, const ObjectiveOptions& opt);
  // Residual vector (a^meas - a^sim) / sqrt(E[(a^meas)^2]) over outputs and used samples,
  // noise-weighted when weighted().
  Eigen::VectorXd residuals(const SubstructureParameters& p) const;
  bool weighted() const { return whitenedScale_ > 0.0; }
  double fitness(const SubstructureParameters& p) const;
  // Band-filtered measured and simulated outputs over the fitted samples (for plots).
  Eigen::MatrixXd measured() const { return measured_; }
  Eigen::MatrixXd simulated(const SubstructureParameters& p) const;

 private:
  // Output i simulated from the interface signals, cut to the record like the measurement:
  // its spectrum times nfft, band lines only, left in ws.spectrum().
  void cutSimulationSpectrum(const Eigen::MatrixXd& Tre, const Eigen::MatrixXd& Tim, Eigen::Index i,
                             dsp::RealFftWorkspace& ws) const;

  const ReducedSubstructure& model_;
  ObjectiveOptions opt_;
  Eigen::Index nfft_ = 0, first_ = 0, last_ = 0, kLo_ = 0, kHi_ = 0, samples_ = 0;
  Eigen::VectorXd omega_;           // lines 1..nfft/2, rad/s
  Eigen::MatrixXd inputRe_, inputIm_;  // interface spectra, lines x 3
  Eigen::MatrixXd measured_;        // outputs x used samples, band-filtered
  Eigen::VectorXd scale_;           // 1 / sqrt(E[(a^meas)^2]) per output
  // Noise whitening (whitenedScale_ 0: none). Band lines kLo..kHi: the measured outputs'
  // spectra (cut to the record, times nfft), the interface and output noise PSDs, and the whitened
  // residuals' common scale.
  Eigen::MatrixXcd measuredSpectrum_;
  Eigen::MatrixXd noiseIn_, noiseOut_;
  double whitenedScale_ = 0.0;
};

// Frequency domain, eq. 4.1: fitness = 1 / (c + sum over band lines and j <= k of
// |S_jk^meas - S_jk^sim| / sqrt(E[a_j^2] E[a_k^2])), S^sim = T S_aa^meas T^H (eq. 2.31), less the
// interface noise term T N_a T^H and against S^meas less N_y when noise is compensated.
// The thesis normalises by E[a_j a_k]; its square-root form here cannot vanish for an
// uncorrelated pair.
//
// With noise compensation (and floors known on every output line), each term is also
// weighted by sqrt(sigma_ref^2 / sigma^2): sigma^2 = P_j v_l + P_l v_j + v_j v_l is the Welch
// estimate's variance of the residual at the true parameters (to a constant), P the measured
// output PSD less N_y, v_j = N_y,j + (T N_a T^H)_jj the residual's noise PSD; sigma_ref^2 is
// the same with N_y for v. The weight is 1 where the input noise is negligible, and takes
// the resonance's amplified input noise out of the terms as the time domain's weight does:
// on the virtual lab's ten 5%-noise records, the support_kr error of the mean falls from
// 1.06% to 0.24% (docs/studies/errors-in-variables-frequency.md).
class FrequencyDomainObjective {
 public:
  FrequencyDomainObjective(const ReducedSubstructure& model, const SubstructureRecord& rec, const ObjectiveOptions& opt);
  // Pooled over several records of the same substructure (one parameter set for all): the
  // spectra average every record's segments, the normalising mean squares every record's
  // samples. E[S_yy] = T E[S_aa] T^H holds for each record, so it holds for the average,
  // whose estimation variance falls with the number of segments. The records must share
  // one sample rate.
  FrequencyDomainObjective(const ReducedSubstructure& model, const std::vector<const SubstructureRecord*>& records,
                           const ObjectiveOptions& opt);
  Eigen::VectorXd residuals(const SubstructureParameters& p) const;  // weighted |S^meas - S^sim| terms
  double fitness(const SubstructureParameters& p) const;
  // Whether the terms carry the errors-in-variables weight (noise compensation with a floor
  // known on every output's line and on the interface).
  bool weighted() const { return noiseOut_.size() > 0; }
  const Eigen::VectorXd& frequencyHz() const { return freqHz_; }
  // Measured and simulated auto-PSD of each output on the band lines (for plots).
  Eigen::MatrixXd measuredPsd() const;
  Eigen::MatrixXd simulatedPsd(const SubstructureParameters& p) const;

 private:
  // Sum of the weighted terms; fills `residuals` when given.
  double evaluate(const SubstructureParameters& p, Eigen::VectorXd* residuals) const;

  const ReducedSubstructure& model_;
  ObjectiveOptions opt_;
  Eigen::VectorXd omega_, freqHz_;
  // Band lines x entries, each entry contiguous over the lines for the vectorised sum.
  // saaFactor_: S_aa = L L^H per line (L lower triangular; S_aa is a positive semidefinite
  // average of outer products), so T S_aa T^H = (T L)(T L)^H costs half the multiply-adds.
  // Columns l00, Re l10, Im l10, Re l20, Im l20, l11, Re l21, Im l21, l22.
  // syyRe_, syyIm_: the output cross-PSD (row-major r * outputs + c). With the force (IV
  // form): S_af (3) and S_yf (outputs).
  Eigen::MatrixXd saaFactor_, syyRe_, syyIm_;
  Eigen::MatrixXcd saf_, syf_;
  Eigen::MatrixXd weight_;                   // 1 / sqrt(E[a_j^2] E[a_k^2])
  Eigen::VectorXd ivWeight_;                 // 1 / sqrt(E[a_j^2] E[f^2])
  Eigen::MatrixXd noiseIn_;                  // N_a on the band lines, L x 3 (zero without compensation)
  // The errors-in-variables weight (empty: none): N_y and the measured auto-PSD less N_y, L x outputs.
  Eigen::MatrixXd noiseOut_, power_;
};

}  // namespace spud::ident
