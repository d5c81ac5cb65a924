#pragma once
// Internals of the diagnosis shared by its files: the dynamic (shaker) stage's model,
// fits and gap sums (dynamic_stage.cpp) and the static, impact and fixity stages
// (static_stages.cpp). Not an API: diagnosis.h is.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "acquisition/substructure/substructure_records.h"
#include "calibration/diagnosis/diagnosis.h"
#include "core/identification/identify.h"
#include "core/session/session_model.h"

namespace spud::diag::detail {


// A model hypothesis: the session's model plus some effects at given values.
struct Applied {
  const Candidate* effect;
  double value;
};

// ---------------------------------------------------------------------------------------
// Dynamic stage.

struct Dynamic {
  const Session* session = nullptr;
  acq::SubstructureSensors plan;
  std::vector<InstrumentResidual> records;
  double lo = 200.0, hi = 500.0;
  ident::Unknown kr, alpha, beta;
  // One mode lies in the band, so alpha and beta are nearly collinear there (only
  // alpha + beta w^2 is seen): the diagnosis fits one damping scale g with
  // (alpha, beta) = g (alphaRef, betaRef), g in [gMin, gMax] (gMax: the session's bounds;
  // gMin: dampingFloor).
  double alphaRef = 0.0, betaRef = 0.0, gMin = 0.0, gMax = 1.0;
  double krStatic = 0.0;
  int fitIterations = 30;  // DiagnosisOptions::fitIterations
  std::shared_ptr<ident::ReducedSubstructure> base;
  // Per record and term of the fit band: |S_rf - S_rf(fine mesh)|^2 of the baseline, the
  // model's discretisation, added to every model's noise floor (see `fine`).
  std::vector<Eigen::MatrixXd> modelFormOf;
  // The session's substructure on a mesh twice as fine: what the model's own discretisation
  // changes in the predicted response is model-form uncertainty, not a gap, and joins the
  // noise floor (as the impact stage does with its frequencies).
  std::shared_ptr<ident::ReducedSubstructure> fine;

  std::shared_ptr<ident::ReducedSubstructure> substructure(const std::vector<Applied>& fx) const {
    bool rebuild = false;
    for (const Applied& a : fx) rebuild |= a.effect->changesSubstructure;
    if (!rebuild) return base;
    Session s = *session;
    for (const Applied& a : fx) {
      s.rig = applyToRig(s.rig, *a.effect, a.value, *session);
      s.channels = applyToChannels(s.channels, *a.effect, a.value);
    }
    // The mesh keeps the session's stations: a moved sensor reads the beam between nodes
    // (FrameModel::selector) rather than moving a node, so its offset changes the response
    // smoothly and never puts a node next to a sensor mass's.
    const SubstructureSpec& ss = s.identification->substructure;
    return std::make_shared<ident::ReducedSubstructure>(buildFrameModel(s.rig, modelStations(*session)), ss.leg,
                                                        ss.interfaceHeight, acq::internalOutputs(s, plan));
  }

  DynamicPrediction prediction(const std::vector<Applied>& fx, const ident::SubstructureParameters& p,
                               std::shared_ptr<ident::ReducedSubstructure>& keep) const {
    keep = substructure(fx);
    DynamicPrediction d;
    d.model = keep.get();
    d.parameters = p;
    bool channelEffects = false;
    for (const Applied& a : fx) channelEffects |= !a.effect->channel.empty() && !a.effect->changesSubstructure;
    if (channelEffects) {
      const Session* s = session;
      const acq::SubstructureSensors* pl = &plan;
      d.gain = [fx, s, pl](int row, double w) {
        const int ch = row < 3 ? pl->interfaceChannel[row] : pl->internal[static_cast<size_t>(row - 3)];
        std::complex<double> g = 1.0;
        for (const Applied& a : fx) g *= channelGain(*a.effect, a.value, s->channels[static_cast<size_t>(ch)], w);
        return g;
      };
    }
    return d;
  }
};

// Sums of the dynamic gap over records. Each channel-line term weighs by its noise,
// 1 / N with N = residualNoise + the baseline's discretisation (`modelForm`): the gap is
// sum |S_rf|^2 / N over sum |S_yf|^2 / N, the floor what noise alone leaves of it. Unweighted,
// a few lines at the resonance, where the interface inputs' noise passes most, carried
// both sums (5 of 74 terms on the virtual lab's null sessions): between null records at
// the truth the ratio gap / floor scattered 0.45-3.1, and a gyro low-pass at z 11 had its
// gap 4% below its floor. Both stay ratios to the force-to-response transfer energy, so
// that minDynamicExcess reads the same.
struct GapSums {
  double num = 0.0, den = 0.0, floor = 0.0;
  long terms = 0;
  // The significance: the lines' whitened statistic (whitenedLine) against its moments
  // without model error; its outputs share the interface inputs' noise, which the
  // per-term weights above leave as it is (it scales the gap and its floor alike).
  double t2 = 0.0, t2Mean = 0.0, t2Variance = 0.0;
  void add(const ResidualSpectra& r, const Eigen::MatrixXd& modelForm) {
    const LineMoments lm = hotellingMoments(r.Srf.rows(), r.nEff);
    // E[|S_rf|^2 / N] without model error, N estimated from the same averages.
    const double termMean = hotellingMoments(1, r.nEff).mean;
    for (Eigen::Index i = 0; i < r.Srf.cols(); ++i) {
      for (Eigen::Index j = 0; j < r.Srf.rows(); ++j) {
        const double n = residualNoise(r, j, i) + modelForm(j, i);
        if (!(n > 0.0)) continue;
        num += std::norm(r.Srf(j, i)) / n;
        den += std::norm(r.Syf(j, i)) / n;
        floor += termMean;
        ++terms;
      }
      t2 += whitenedLine(r, i, modelForm.col(i));
      t2Mean += lm.mean, t2Variance += lm.variance;
    }
  }
  void add(const GapSums& o) {
    num += o.num, den += o.den, floor += o.floor, terms += o.terms;
    t2 += o.t2, t2Mean += o.t2Mean, t2Variance += o.t2Variance;
    recordZ.push_back(o.z());
  }
  // The z of each record added: the stage's z is their median, so that a gap must show in
  // most held-out records, not in one record that no model of the library explains.
  std::vector<double> recordZ;
  double medianZ() const {
    if (recordZ.empty()) return z();
    std::vector<double> v = recordZ;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
  double gap() const { return den > 0 ? num / den : 0.0; }
  double noiseFloor() const { return den > 0 ? floor / den : 0.0; }
  double z() const { return t2Variance > 0 ? (t2 - t2Mean) / std::sqrt(t2Variance) : 0.0; }
};

// The fitted unknowns of one dynamic fit: session unknowns (scaled to [0, 1] between
// their bounds) and the effects' parameters (log or linear between theirs).
struct Layout {
  bool pinKr = false;
  std::vector<const Candidate*> effects;
  int size() const { return (pinKr ? 1 : 2) + static_cast<int>(effects.size()); }
};

struct FitResult {
  ident::SubstructureParameters p;
  std::vector<double> effectValues, effectSe;
  double krSe = 0.0;
  double chi2 = 0.0;
  long residuals = 0;
  bool ok = false;
  bool converged = false;  // Ceres stopped on a tolerance, not at its iteration limit
  int iterations = 0;
  std::vector<double> x;  // the fitted unknowns on [0, 1]
};

// "" for a converged fit, else what to tell: `what` (e.g. "fold 2") stopped without
// converging, with the iteration count and the fitted fixity.
std::string convergenceNote(const FitResult& fit, const std::string& what);

// The least damping scale g at which the records' circular model holds: every in-band mode
// of the substructure (at `p`'s fixity) decays by kWrapDecays time constants within the
// records' shortest wrap lag (InstrumentResidual::wrapSeconds). Below it the prediction on
// the padded record's lines is not the response to the record: a fit let free to reach no
// damping found minima wherever the undamped mode crossed a line (every 14 N m/rad of
// fixity on the 1:210 leg), with standard errors 30 times too small.
constexpr double kWrapDecays = 5.0;
double dampingFloor(const Dynamic& d, const ident::SubstructureParameters& p);
// p's damping as the scale g of the session's (alpha, beta) = g (alphaRef, betaRef).
double dampingScale(const Dynamic& d, const ident::SubstructureParameters& p);

inline double toUnit(double v, const ident::Unknown& u) { return (v - u.min) / (u.max - u.min); }
inline double fromUnit(double x, const ident::Unknown& u) { return u.min + x * (u.max - u.min); }
// Effects are fitted on [0, 1] between their bounds (on a log scale for positive physical
// quantities), so that every unknown has the same numerical-differentiation step.
inline double effectToX(double v, const Candidate& c) {
  return c.logScale ? std::log(v / c.min) / std::log(c.max / c.min) : (v - c.min) / (c.max - c.min);
}
inline double effectFromX(double x, const Candidate& c) {
  return c.logScale ? c.min * std::exp(x * std::log(c.max / c.min)) : c.min + x * (c.max - c.min);
}


// Fits of the session's unknowns and the effects to the records `recs` from every
// combination of `starts` and `effectStarts` (one weight set; the best chi-square wins).
FitResult fitDynamic(const Dynamic& d, const std::vector<int>& recs, const Layout& l, const std::vector<Applied>& fixed,
                     const std::vector<ident::SubstructureParameters>& starts, const std::vector<std::vector<double>>& effectStarts);
// The fit-band gap of records `recs` against their noise and the baseline's discretisation.
GapSums dynamicGap(const Dynamic& d, const std::vector<int>& recs, const std::vector<Applied>& fx, const ident::SubstructureParameters& p);
// The gap map over every record, channel and band, 0 to Nyquist. Each cell's floor is the
// model's residual noise plus a discretisation part: from `floors` (the baseline's cells)
// when given, else the model's own change on the finer mesh.
std::vector<MapCell> gapMap(const Dynamic& d, const std::vector<Applied>& fx, const ident::SubstructureParameters& p,
                            double bandWidth, double zSig, double minExcess, const std::vector<MapCell>* floors = nullptr);

struct StageData {
  std::optional<cal::SwayMeasurement> sway;
  std::vector<cal::FrequencyMeasurement> frequencies;
  std::optional<std::pair<double, double>> springKr;  // instrumented support: value, SE
  std::string springName;
  // Relative discretisation uncertainty of each model frequency: the change when the
  // session's mesh is halved. Added in quadrature to the impact uncertainty, so that a
  // model right to its mesh is at the noise floor (the impact peaks are known to 1e-4).
  Eigen::VectorXd frequencyModelError;
  // Per measured frequency, the shape of the model mode it is paired with at the session's
  // rig (nearest in frequency there), sampled at shapeStations (mode_pairing.cpp): at any
  // other rig the peak is compared with the mode of that shape.
  std::vector<Location> shapeStations;
  std::vector<Eigen::VectorXd> peakShapes;
};

// A rig's natural frequencies and the shapes of the modes that peaks at peaksHz can be
// paired with, sampled at stations (u and v at each, rows 2i and 2i + 1).
struct SampledModes {
  Eigen::VectorXd frequencyHz;          // every mode, ascending
  std::vector<Eigen::Index> selected;   // the modes with a shape
  Eigen::MatrixXd shapes;               // one column per selected mode
};
std::vector<Location> shapeStations(const RigSpec& rig);
SampledModes sampledModes(const RigSpec& rig, const std::vector<Location>& stations, const std::vector<double>& peaksHz);
// Pairs each of d.frequencies with the session rig's mode nearest in frequency and keeps
// that mode's sampled shape (d.shapeStations, d.peakShapes).
void pairPeaksWithModes(StageData& d, const RigSpec& sessionRig);
// The mode (an index into sm.frequencyHz) most like `reference` by the modal assurance
// criterion, among those within an octave of the peak (or the nearest mode).
Eigen::Index pairedMode(const SampledModes& sm, const Eigen::VectorXd& reference, double peakHz);

StageData stageData(const Session& s, std::vector<std::string>& notes);
bool hasData(Stage st, const StageData& d);

// A static or impact stage's normalised residuals (model - measured) / u, one per
// measurement, always the same measurements in the same order whatever the rig.
struct StageResiduals {
  std::vector<double> r;
  std::vector<double> practical;  // |model - measured| / measured over the measurement's resolution: >= 1 is a real difference
  std::vector<std::string> details;
};
StageResiduals staticResiduals(const RigSpec& rig, const StageData& d);
StageResiduals impactResiduals(const RigSpec& rig, const StageData& d);
StageResiduals residualsOf(Stage st, const RigSpec& rig, const StageData& d);
StageGap stageFrom(Stage st, const StageResiduals& res, double zSig);
StageGap staticStage(const RigSpec& rig, const StageData& d, double zSig);
StageGap impactStage(const RigSpec& rig, const StageData& d, double zSig);
StageGap fixityStage(double krDynamic, double krSe, const StageData& d, double zSig);
// Whether hypothesis c brings at least one stage that disagrees in the baseline to its floor
// on held-out data (it is not in c.openAfter): what the verdict names must.
bool closesAStage(const CandidateResult& c, const std::vector<StageGap>& baseline);
// The fixity stage's 1-sigma: the spring test's and the shaker fit's standard errors together.
double fixityUncertainty(double krSe, const StageData& d);
// The smallest |support_kr from the shaker records - the spring test's| the fixity stage
// calls significant (N m/rad): what a change the shaker fit absorbs into support_kr must
// exceed to be seen at all.
double smallestFlaggedFixityShift(double krSe, const StageData& d, double zSig);
StageGap stageOf(Stage st, const RigSpec& rig, const StageData& d, double zSig);
RigSpec rigWith(const Session& s, const std::vector<Applied>& fx);

struct Measurement {
  Stage stage;
  size_t index;  // into the stage's StageResiduals
};
// The measurements of the stages in `on` that the effect changes (compared at two values
// across its range); the others cannot check it.
std::vector<Measurement> informativeMeasurements(const Session& s, const Candidate& c, const std::vector<Stage>& on, const StageData& d);
// "sway stiffness (supports blocked)", "mode 2", ...
std::string measurementName(const Measurement& m, const RigSpec& rig, const StageData& d);
// 1-D least-squares fit of a rig effect to the measurements of the stages in `on`, all of
// them or all but `leaveOut` (a coarse scan, then golden section on the effect's scale),
// with the effects `fixed` applied at their values.
double fitRigEffect(const Session& s, const Candidate& c, const std::vector<Stage>& on, const StageData& d,
                    std::optional<Measurement> leaveOut = std::nullopt, const std::vector<Applied>& fixed = {});
// Rig effects fitted together: one is fitRigEffect; two alternate 1-D fits (two rounds),
// then Levenberg-Marquardt from there and from the unit box's inner corners, the lowest
// chi-square winning. With `near` (the values of a fit to all measurements, when this one
// leaves one out), two effects are polished from there only.
std::vector<double> fitRigEffects(const Session& s, const std::vector<const Candidate*>& cs, const std::vector<Stage>& on,
                                  const StageData& d, std::optional<Measurement> leaveOut, const std::vector<Applied>& fixed,
                                  const std::vector<double>* near = nullptr);
// How much wider than the measurement's own error the prediction of `heldOut` is, when the
// effects were fitted (at `values`) to the other measurements of the stages in `on`:
// sqrt(1 + g^T (J^T J)^-1 g), with J and g the normalised residuals' slopes in the effects'
// unit coordinates (numerical). Dividing the held-out residual by it gives the externally
// studentised residual of leave-one-out regression: a measurement the others cannot pin the
// effect for is not counted as refuting it. Infinity when the others do not see the effects.
double predictionInflation(const Session& s, const std::vector<const Candidate*>& cs, const std::vector<double>& values,
                           const std::vector<Stage>& on, const StageData& d, const Measurement& heldOut,
                           const std::vector<Applied>& fixed);
// The standard errors of the rig effects fitted (at `values`) to the stages in `on`, in
// their physical units: sqrt(diag((J^T J)^-1)) of the normalised residuals' slopes, widened
// by sqrt(reduced chi-square) when it exceeds one. Infinity for an effect those
// measurements do not determine.
std::vector<double> rigEffectStdErrors(const Session& s, const std::vector<const Candidate*>& cs, const std::vector<double>& values,
                                       const std::vector<Stage>& on, const StageData& d, const std::vector<Applied>& fixed);
std::string fmt(double v);

// ---------------------------------------------------------------------------------------
// Hypotheses (hypothesis.cpp): the session's model plus one or two candidate effects,
// fitted where the effects are visible and checked on what the fits never saw.

// The record indices 0..n-1 not in `held`.
std::vector<int> complement(int n, const std::vector<int>& held);

// What the baseline (the session's model as it is) leaves for the hypotheses to beat.
struct Baseline {
  const Session* session = nullptr;
  const DiagnosisOptions* options = nullptr;
  const StageData* stageData = nullptr;
  const Dynamic* dynamic = nullptr;
  bool haveDynamic = false;
  std::vector<std::vector<int>> folds;  // held-out records of each fold
  FitResult all;                        // the session's unknowns fitted on every record
  std::vector<FitResult> fold;          // ... on each fold's training records
  std::vector<StageGap> stages;         // static, impact, dynamic (held-out) and, with a spring test, fixity
  std::vector<MapCell> map;             // the gap map with the baseline's noise floors
  std::function<void(const std::string& what)> stepDone;  // progress and cancel (one call per fold)
  int records() const { return static_cast<int>(dynamic->records.size()); }
  const StageGap& stage(Stage st) const;
};

// A pair's first effect as its single fit left it: the pair's fits start from there.
struct AnchorStart {
  const Candidate* effect = nullptr;
  double value = 0.0;
  double supportKr = 0.0;
};

// The hypothesis "the session's model plus the effects `cs`" (one or two), evaluated.
// `rigStagesFirst`: the rig changes that canFitRigStagesFirst allows are fitted to the
// static and impact tests only (checked by leaving one measurement out) and the shaker
// records fit support_kr, the damping and the other effect of a pair with them held there
// (checked on the held-out records): for a rig change that the one mode in the shaker band
// would trade against support_kr.
CandidateResult evaluateHypothesis(const Baseline& b, const std::vector<const Candidate*>& cs, const AnchorStart* anchor = nullptr,
                                   bool rigStagesFirst = false);
// A rig change the shaker records see whose static/impact tests have two or more
// measurements it changes: it can be fitted there first.
bool canFitRigStagesFirst(const Baseline& b, const Candidate& c);

}  // namespace spud::diag::detail
