#pragma once
// Natural frequencies and damping from hammer (impact) tests (thesis 5.2.3): detect each
// hit, window and FFT each response (zero-padded), average the power over hits and
// channels, pick the peaks, and estimate each mode three ways: a log-parabola on the
// averaged spectrum, Jacobsen's estimator on each complex spectrum, and a least-squares
// single-mode fit of each hit's spectra (sdof_fit.h), which is the reported value. The
// uncertainty of a frequency is the spread of the per-hit estimates (standard error of
// their mean); with one hit it falls back to the fit's covariance. Damping comes from the
// fit and from the half-power bandwidth, both corrected for the exponential window. With
// a force channel, H1, H2 and coherence are estimated too.
#include <optional>
#include <string>
#include <vector>

#include "calibration/impact/frf.h"
#include "calibration/impact/hit_detection.h"
#include "calibration/impact/impact_record.h"

namespace spud::cal {

struct ImpactOptions {
  Eigen::Index segmentSamples = 4096;  // samples per hit (the FFT frame before padding)
  int zeroPadFactor = 4;               // FFT length = fast length >= factor x segment
  HitDetectionOptions hits;
  double exponentialEnd = 0.01;        // exponential window value at the segment end; 1 = none
  double forceWindowDuration = 0.02;   // s kept after the trigger on the force channel
  double forceWindowTaper = 0.005;     // s of cosine taper after that
  double minFrequency = 1.0;           // Hz, peak search band
  double maxFrequency = 0.0;           // Hz; <= 0 means 0.45 x sample rate
  int maxModes = 3;
  double peakThreshold = 0.01;         // a peak needs this fraction of the largest peak's power
  double peakFloorRatio = 10.0;        // and this multiple of the band's median power (noise floor)
  double peakProminence = 4.0;         // and this multiple of its higher valley (peak_estimators.h)
  // Peaks picked by the technician (Hz; session "impact_analysis.peak_hints_hz"): when
  // given, each mode is the averaged spectrum's largest line within 2% (at least 3 lines
  // of the analysis resolution) of a hint, instead of the automatic search.
  std::vector<double> peakHintsHz;
  bool IsValid(std::string* error) const;
};

struct ModeEstimate {
  double frequency = 0.0;           // Hz, natural frequency from the SDOF fit (mean over hits)
  double uncertainty = 0.0;         // Hz, standard error of that mean (fit SE with one hit)
  double spread = 0.0;              // Hz, standard deviation over hits (0 with one hit)
  double dampingRatio = 0.0;        // from the fit, window-corrected (mean over hits)
  double dampingUncertainty = 0.0;  // standard error over hits (the fit's with one hit)
  double halfPowerDampingRatio = -1.0;  // from the averaged spectrum, window-corrected; < 0: not measurable
  double quadraticFrequency = 0.0;  // Hz, log-parabola peak of the averaged spectrum (damped peak)
  double jacobsenFrequency = 0.0;   // Hz, Jacobsen, mean over hits and channels (damped peak)
  std::vector<double> perHitFrequency, perHitDamping;
};

struct ImpactSummary {
  std::vector<std::pair<int, Hit>> hits;   // (record index, hit)
  std::vector<double> thresholds;          // per record
  double sampleRate = 0.0;
  double resolution = 0.0;                 // Hz, fs / segment (before padding)
  double lineSpacing = 0.0;                // Hz, fs / FFT length
  double exponentialTau = 0.0;             // s; 0 without exponential window
  Eigen::VectorXd frequency, averagedPower;  // the averaged spectrum, for plots
  std::vector<ModeEstimate> modes;         // by increasing frequency
  std::optional<FrfEstimate> frf;          // when every record has a force channel
  std::vector<std::string> warnings;
};

// Throws spud::InputError naming the record for a record with no hit, mismatched sample
// rates or channel counts, or a record too short for one segment; spud::NumericalError
// when the averaged spectrum has no peak in the band.
ImpactSummary analyseImpacts(const std::vector<ImpactRecord>& records, const ImpactOptions& options);

}  // namespace spud::cal
