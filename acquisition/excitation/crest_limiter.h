#pragma once
// Crest-factor limiting with spectrum repair (iterative clipping and filtering): clip
// the signal at k x RMS, put the clipped signal's spectrum back on the target (every
// in-band line to its target magnitude, keeping the new phase; every other line to
// zero), and repeat. Each pass moves energy from the peaks into the phases, so the
// crest factor falls while the amplitude spectrum stays exactly the requested one.
//
// Gaussian noise has a crest factor of 4-5 over a few thousand samples; sigma clipping
// at 3 RMS would otherwise hit the shaker with peaks it was not sized for, and a bare
// clip would spread energy over the whole spectrum.
#include <Eigen/Core>
#include <functional>

namespace spud::acq {

// Maps the core signal (whose spectrum is held) to the drive the crest factor is judged
// on, e.g. the core with its fades applied. It must only scale samples by factors in
// [0, 1] (or repeat them), so that clipping the core at L bounds the drive at L.
using DriveRenderer = std::function<Eigen::VectorXd(const Eigen::VectorXd& core)>;

struct CrestLimitOptions {
  double limit = 3.0;        // peak / RMS of the rendered drive
  int maxIterations = 200;   // clip-and-repair passes
  // When the passes stop above the limit: clip the rendered drive once more (random
  // signals), or refuse (periodic signals, whose lines must stay clean).
  bool allowFinalClip = true;
  // Refuse when that final clip changes the drive by more than this (energy ratio, dB).
  double maxFinalClipDistortionDb = -40.0;
};

struct CrestLimitSummary {
  double initialCrest = 0.0;   // of the rendered drive before limiting
  double crest = 0.0;          // of the returned drive
  int iterations = 0;          // clip-and-repair passes made
  bool finalClip = false;      // whether the last resort clip was applied
  double finalClipDistortionDb = -400.0;  // energy of that clip's change relative to the drive
};

// One-sided magnitude target on the n/2+1 DFT lines of an n-sample core: repair sets
// line k to target[k] (keeping the phase), so target[k] == 0 keeps it empty.
// Returns the repaired core (n samples, real; the Nyquist line stays real).
Eigen::VectorXd repairSpectrum(const Eigen::VectorXd& core, const Eigen::VectorXd& targetMagnitude);

// Limits `core` in place (its spectrum stays on `targetMagnitude`) and returns the drive
// render(core), finally clipped if allowed and needed, in `drive`. Throws spud::InputError
// (field "crest_limit") when the limit cannot be met within the options' bounds.
CrestLimitSummary limitCrestFactor(Eigen::VectorXd& core, const Eigen::VectorXd& targetMagnitude,
                                   const DriveRenderer& render, const CrestLimitOptions& opt, Eigen::VectorXd& drive);

// Peak |x| / RMS over the active span (see measureSignal); 0 for an all-zero signal.
double crestFactor(const Eigen::VectorXd& x);

}  // namespace spud::acq
