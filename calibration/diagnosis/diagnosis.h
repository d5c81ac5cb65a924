#pragma once
// Sim-to-real gap diagnosis (issue 8): where the session's model and its measurements
// disagree (the gap map), which unmodelled effect of the candidate library explains it,
// and how far the gap shrinks once that effect is added, measured on data the fit never
// saw: shaker records of other force signals (k-fold) and other test stages.
//
// Gap measures, each with its own noise floor so that "no gap" can be said:
//  - static and impact stages: normalised residuals (model - measured) / u, with u the
//    measurement's standard uncertainty; z = (chi2 - n) / sqrt(2 n); a gap also needs a
//    relative difference above the stage's resolution (0.5% stiffness, 0.1% frequency).
//  - dynamic stage (shaker records): the residual of the substructure prediction
//    cross-correlated with the hull force (instrument_residual.h); gap = sum |S_rf|^2 / N
//    over sum |S_yf|^2 / N (the relative error of the force-to-response transfer, each
//    channel-line term weighed by its noise N = (S_rr S_ff - |S_rf|^2) / (n_eff - 1)),
//    floor = what noise alone leaves of it, and z from each Welch line's residual whitened across the outputs by its
//    noise covariance (whitenedLine: complex Hotelling T^2, summed over lines against
//    its mean and variance), the median over the held-out records; a gap also needs
//    gap - floor >= minDynamicExcess. The gap map's cells (one channel, one band) show the
//    unweighted ratios; their z sums each term over its own noise against the J = 1
//    Hotelling moments.
// A candidate's held-out z is compared with the baseline's on the same data; the shrink
// is 100 (1 - mean of z_after / z_before) over the stages where the baseline gap is
// significant, each stage weighing the same.
#include <atomic>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "calibration/diagnosis/effect_library.h"
#include "calibration/diagnosis/instrument_residual.h"
#include "calibration/model/model_calibration.h"
#include "core/session/session.h"
#include "core/util/error.h"

namespace spud::diag {

struct DiagnosisOptions {
  std::string effects = "all";
  int folds = 5;
  std::uint64_t seed = 1;
  int jobs = 1;                // candidates evaluated in parallel (capped at the cores)
  double bandWidthHz = 25.0;   // gap-map bands, from 0 to Nyquist
  double significanceZ = 3.0;  // a gap or a shrink below this many noise sigmas is noise
  // Practical significance, beside the statistical one: a shaker-stage gap is a gap only
  // when the excess over the floor exceeds this fraction of the force-to-response transfer
  // energy, and a candidate explains the gap only when it shrinks it by minShrinkPct.
  // Off by default: the 1% it was (659d064) hid null sessions' z of 3, which came from an
  // overconfident statistic; with the whitened z the nulls sit at -0.5 and that 1% hid a
  // 65 us skew, a 1600 Hz gyro low-pass and a 20 mm sensor offset that the shaker records
  // show at z 4-12 (docs/studies/diagnosis-study-session18.md).
  double minDynamicExcess = 0.0;
  double minShrinkPct = 20.0;
  // Levenberg-Marquardt iterations of each shaker-record fit (3-6 suffice on the demo); a
  // fit that stops at the limit is reported (notes, candidates' warnings).
  int fitIterations = 30;
  ResidualOptions residual;
  std::vector<std::string> records;  // labels to use (empty: all)
  // Hooks for a front end that runs the diagnosis in the background; neither changes a
  // result. `progress(fraction, what)` is called after each step (a record read, a fit of
  // the baseline, a fold of a candidate), one call at a time but from whichever thread
  // finished the step. `cancel` is polled at the same points: once it is true, diagnose
  // throws DiagnosisCancelled (within one fit of the moment it was set).
  std::function<void(double fraction, const std::string& what)> progress;
  const std::atomic<bool>* cancel = nullptr;
};

// Thrown by diagnose when DiagnosisOptions::cancel was set.
class DiagnosisCancelled : public Error {
 public:
  DiagnosisCancelled() : Error("diagnosis cancelled") {}
};

struct MapCell {
  std::string stage, channel;
  double loHz = 0.0, hiHz = 0.0;
  double gap = 0.0, noiseFloor = 0.0;
  double modelFormFloor = 0.0;  // the part of noiseFloor from the model's discretisation
  double residualEnergy = 0.0;  // sum S_rr / sum S_yy
  double psdLogRatio = 0.0;     // log10(sum S_yy / sum S_ss)
  double coherence = 0.0;       // mean |S_rf|^2 / (S_rr S_ff): residual coherence with the force
  bool significant = false;
};

struct StageGap {
  std::string stage;
  int measurements = 0;
  double gap = 0.0, noiseFloor = 0.0;  // static/impact: chi2/n and 1
  double z = 0.0;
  bool significant = false;
  std::vector<std::string> details;  // one line per measurement
};

struct GapLocation {
  std::string stage;
  std::vector<std::string> channels;
  double loHz = 0.0, hiHz = 0.0;
  std::string region;  // from the map and the stages
  // Where the effects of the verdict act (empty without an explaining hypothesis): the
  // residual projected on the candidates' own patterns, which the fits do.
  std::string explainedAt;
};

// One effect of a hypothesis with its fitted parameter.
struct EffectFit {
  std::string effect, channel, parameter, unit;
  double value = 0.0, stdError = 0.0;
  std::string name() const { return channel.empty() ? effect : effect + "(" + channel + ")"; }
};

// A hypothesis, the session's model plus one effect (a candidate) or two (a pair), and how
// it did on the data its fits never saw.
struct CandidateResult {
  // The (first) effect.
  std::string effect, channel, parameter, unit;
  double value = 0.0, stdError = 0.0;
  std::vector<EffectFit> also;  // a pair's second effect (empty for a single effect)
  std::vector<std::string> fittedOn, checkedOn;  // stages
  double trainGap = 0.0, heldoutGap = 0.0;       // held-out: total z after
  double heldoutBefore = 0.0;                    // the baseline's total z on the same data
  double heldoutShrinkPct = 0.0;
  bool significant = false;
  bool validated = true;  // false: no held-out data the effect can change
  double bic = 0.0, bicBaseline = 0.0;
  double supportKrAfter = 0.0;
  std::vector<std::string> atBound;  // fitted unknowns that ended at a search bound (support_kr, the effect's)
  std::vector<std::string> warnings;  // fits that stopped at their iteration limit, with the values there
  std::map<std::string, double> stageZAfter, stageZBefore;
  // Stages whose held-out gap is still significant with the hypothesis (statistically and
  // above the stage's resolution): empty when it closes the gap.
  std::vector<std::string> openAfter;
  // A pair only: it explains significantly more of the held-out gap than the best single
  // candidate (what the verdict needs before it names two effects).
  bool beatsSingle = false;
  std::vector<MapCell> mapAfter;
  // "effect", "effect(channel)"; a pair: "first+second".
  EffectFit first() const { return {effect, channel, parameter, unit, value, stdError}; }
  std::string name() const {
    std::string n = first().name();
    for (const EffectFit& e : also) n += "+" + e.name();
    return n;
  }
};

struct DiagnosisReport {
  std::vector<StageGap> stages;
  std::vector<MapCell> map;
  double dynamicGap = 0.0, dynamicFloor = 0.0;
  GapLocation location;
  std::vector<double> recordKr, recordKrSe;  // per-record identification with the session's model
  double krScatterChi2 = 0.0;  // of the per-record kr about their mean, in their SEs
  int krScatterDof = 0;
  double supportKrStatic = 0.0, supportKrBefore = 0.0;
  double supportKrBeforeStdError = 0.0;  // of supportKrBefore (delta method, every record)
  double alphaBefore = 0.0, betaBefore = 0.0;  // the Rayleigh damping fitted with it
  double dampingScaleFloor = 0.0;        // the fits' least damping scale g, (alpha, beta) = g x the session's
  std::vector<CandidateResult> candidates;  // best first
  // Greedy pairs, tried when no single candidate closes the gap: the two best single
  // candidates each with the others that change a stage they left open, fitted jointly and
  // checked on the same held-out data; best first.
  std::vector<CandidateResult> pairs;
  std::vector<NotTested> notTested;
  struct Verdict {
    std::string effect;  // "<name>", "<first>+<second>" (a pair), "none" or "unexplained"
    std::string sentence;
    double heldoutShrinkPct = 0.0;
    double supportKrBefore = 0.0, supportKrAfter = 0.0;
    std::vector<std::string> equallyLikely;
    std::optional<std::string> discriminatingMeasurement;
    std::string revealingStage;
  } verdict;
  std::vector<std::string> notes;
  // Baseline fits that stopped at their iteration limit; the candidates carry their own.
  std::vector<std::string> warnings;
  // These and every candidate's warnings, the candidate named in each.
  std::vector<std::string> allWarnings() const;
};

// Runs the whole diagnosis on a session. Throws InputError for sessions it cannot
// diagnose (no identification block, no force channel, records too short).
DiagnosisReport diagnose(const Session& s, const DiagnosisOptions& o);

}  // namespace spud::diag
