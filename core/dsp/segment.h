#pragma once
// Forcing-window extraction: the study fits the 4096 samples "under force application"
// of a 10k-sample record. The force channel tells where the shaker starts pushing.
#include <Eigen/Core>
#include <string>

namespace spud::dsp {

struct ForcingWindowOptions {
  Eigen::Index samples = 4096;      // length of the window
  double thresholdFraction = 0.05;  // onset: first |f - baseline| above this fraction of the peak
  Eigen::Index preTrigger = 0;      // samples kept before the onset
  Eigen::Index baselineSamples = 0; // > 0: baseline = mean of the first samples (else 0)
};

struct ForcingWindow {
  Eigen::Index start = 0;   // first sample of the window
  Eigen::Index onset = 0;   // first sample above the threshold
  Eigen::Index samples = 0;
};

// Finds the window in `force`. Throws spud::InputError (where = `what`) when the force
// never rises above the threshold or the record ends before start + samples: the window
// is never silently shortened.
ForcingWindow findForcingWindow(const Eigen::Ref<const Eigen::VectorXd>& force, const ForcingWindowOptions& o,
                                const std::string& what = "force channel");

// x[w.start .. w.start + w.samples).
Eigen::VectorXd extract(const Eigen::Ref<const Eigen::VectorXd>& x, const ForcingWindow& w);

}  // namespace spud::dsp
