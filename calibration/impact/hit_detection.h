#pragma once
// Finds the hammer hits in an impact record: the first sample of each burst whose
// magnitude crosses a trigger threshold, with a hold-off so that one hit's ringing does
// not trigger again, and the start of its analysis segment a pre-trigger earlier.
//
// The automatic threshold is a multiple of the record's noise floor, estimated as the RMS
// of its quietest blocks (10th percentile of 50 ms block RMS): a record with no hit must
// stay quiet, so the threshold cannot be relative to the record's own maximum.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace spud::cal {

struct HitDetectionOptions {
  double threshold = 0.0;       // absolute, units of the trigger signal; <= 0: automatic
  double thresholdFactor = 6.0; // automatic threshold = factor x noise RMS (Gaussian noise
                                // of 40k samples peaks near 4.3 sigma)
  double preTrigger = 0.01;     // s of signal kept before the crossing
  double holdoff = -1.0;        // s after a crossing in which no new hit starts; < 0: one segment
  bool IsValid(std::string* error) const;
};

struct Hit {
  Eigen::Index trigger = 0;     // sample of the threshold crossing
  Eigen::Index start = 0;       // first sample of the segment (trigger - pre-trigger, >= 0)
  double peak = 0.0;            // largest |trigger signal| within the segment
};

struct HitDetection {
  std::vector<Hit> hits;
  double threshold = 0.0;       // the threshold used
  double noiseRms = 0.0;        // the noise floor estimate
};

// `traces` (samples x channels) is the hammer force when there is one, else the
// responses; a sample triggers when triggerSignal() of it reaches the threshold.
// `segment` is the analysis length in samples. Throws spud::InputError(where, ...) when
// no hit crosses the threshold, telling the largest value and the threshold.
HitDetection detectHits(const Eigen::Ref<const Eigen::MatrixXd>& traces, double sampleRate, Eigen::Index segment,
                        const HitDetectionOptions& options, const std::string& where);

// max_c |x(i, c) - median_c| per sample: the responses' envelope for triggering, with
// each channel's offset (accelerometer bias) removed by its median.
Eigen::VectorXd triggerSignal(const Eigen::Ref<const Eigen::MatrixXd>& x);

}  // namespace spud::cal
