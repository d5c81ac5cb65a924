#include "calibration/diagnosis/diagnosis.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <functional>
#include <mutex>
#include <numeric>
#include <sstream>
#include <thread>

#include "calibration/diagnosis/diagnosis_internal.h"
#include "core/session/session_model.h"
#include "core/util/error.h"
#include "core/util/rng.h"

namespace spud::diag {
namespace {

using namespace detail;

// ---------------------------------------------------------------------------------------

std::vector<std::vector<int>> makeFolds(int n, int k, std::uint64_t seed) {
  std::vector<int> idx(static_cast<size_t>(n));
  std::iota(idx.begin(), idx.end(), 0);
  Rng rng(seed);
  for (int i = n - 1; i > 0; --i) std::swap(idx[static_cast<size_t>(i)], idx[static_cast<size_t>(rng.next() % static_cast<std::uint64_t>(i + 1))]);
  std::vector<std::vector<int>> folds(static_cast<size_t>(k));
  for (int i = 0; i < n; ++i) folds[static_cast<size_t>(i % k)].push_back(idx[static_cast<size_t>(i)]);
  return folds;
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i];
  return out;
}

// What the shaker fit cannot see of its own support: a compliance in series with the spring
// only lowers the support_kr it fits, so it shows in the fixity stage alone, and only beyond
// the shift that stage flags.
struct PivotResolution {
  double springKr = 0.0;       // the spring test's, N m/rad
  double shakerKr = 0.0;       // the shaker records' (the baseline fit)
  double smallestShift = 0.0;  // smallestFlaggedFixityShift, N m/rad
};

GapLocation locate(const Session& s, const std::vector<MapCell>& map, const std::vector<StageGap>& stages,
                   const std::optional<PivotResolution>& pivot) {
  GapLocation loc;
  std::map<std::string, double> byChannel;
  double total = 0.0;
  const MapCell* top = nullptr;
  for (const MapCell& c : map) {
    if (!c.significant) continue;
    const double ex = c.gap - c.noiseFloor;
    byChannel[c.channel] += ex;
    total += ex;
    if (!top || ex > top->gap - top->noiseFloor) top = &c;
  }
  const StageGap* strongest = nullptr;
  for (const StageGap& g : stages)
    if (g.significant && (!strongest || g.z > strongest->z)) strongest = &g;
  // The fixity stage is the shaker records' own: a fit that absorbed the effect in
  // support_kr leaves its residual at the floor in band, and the map's significant cells
  // (beyond the band, say) are then where it shows.
  const bool shakerStrongest = !strongest || strongest->stage == "dynamic" || strongest->stage == "fixity";
  if (!top || !shakerStrongest) {
    if (strongest) loc.stage = strongest->stage;
    // The shaker records disagree when their residual does or when the fixity they give is
    // far from the spring test's: both stages are the instrumented substructure's.
    const bool dynamicGap = std::any_of(stages.begin(), stages.end(), [](const StageGap& g) {
      return (g.stage == "dynamic" || g.stage == "fixity") && g.significant;
    });
    const bool dynamicData = std::any_of(stages.begin(), stages.end(), [](const StageGap& g) { return g.stage == "dynamic" && g.measurements > 0; });
    if (!loc.stage.empty() && !dynamicData)
      loc.region = "the " + loc.stage + " stage disagrees; without shaker records the instrumented substructure cannot be told from the rest of the rig";
    else if (!loc.stage.empty() && dynamicGap)
      loc.region = "the " + loc.stage + " stage disagrees most; the shaker records' substructure response disagrees too (see the map and the fixity stage)";
    else if (!loc.stage.empty()) {
      loc.region = "outside the instrumented substructure: the " + loc.stage +
                   " stage disagrees while the shaker records' substructure response is at the noise floor (legs above the "
                   "interface, leg joints, hull or supports of the other legs)";
      // The largest joint the fixity stage would not flag against the shift it saw: its
      // upper confidence bound. Delta / kr = x / (1 + x) for a compliance x times the spring's.
      const double shift = pivot ? pivot->springKr - pivot->shakerKr + pivot->smallestShift : 0.0;
      if (pivot && shift > 0.0 && shift < pivot->springKr) {
        const double f = shift / pivot->springKr, x = f / (1.0 - f);
        const int leg = s.identification->substructure.leg;
        loc.region += "; or at leg " + s.rig.legs[static_cast<size_t>(leg)].id +
                      "'s support pivot: the shaker records' support_kr (" + fmt(pivot->shakerKr) +
                      " N m/rad) allows a joint in series with the spring of up to " + fmt(100.0 * x) +
                      "% of its compliance (the fixity stage flags a shift of " + fmt(pivot->smallestShift) + " N m/rad)";
      }
    }
    return loc;
  }
  loc.stage = "dynamic";
  double lo = top->loHz, hi = top->hiHz, hMin = 1e9, hMax = -1e9;
  for (const auto& [ch, ex] : byChannel)
    if (ex >= 0.3 * total) {
      loc.channels.push_back(ch);
      for (const ChannelSpec& c : s.channels)
        if (c.channel == ch) hMin = std::min(hMin, c.at.height), hMax = std::max(hMax, c.at.height);
    }
  for (const MapCell& c : map)  // the contiguous significant bands around the largest cell
    if (c.significant && c.channel == top->channel && c.hiHz >= lo - 1e-9 && c.loHz <= hi + 1e-9) lo = std::min(lo, c.loHz), hi = std::max(hi, c.hiHz);
  for (int pass = 0; pass < 100; ++pass) {
    bool grew = false;
    for (const MapCell& c : map)
      if (c.significant && c.channel == top->channel && ((std::abs(c.hiHz - lo) < 1e-9) || (std::abs(c.loHz - hi) < 1e-9))) {
        lo = std::min(lo, c.loHz), hi = std::max(hi, c.hiHz), grew = true;
      }
    if (!grew) break;
  }
  loc.loHz = lo, loc.hiHz = hi;
  const int leg = s.identification->substructure.leg;
  std::ostringstream r;
  r << "leg " << s.rig.legs[static_cast<size_t>(leg)].id << " below the interface, ";
  if (hMin == hMax) r << "at " << hMin << " m (";
  else r << hMin << "-" << hMax << " m (";
  r << joined(loc.channels);
  r << "), " << lo << "-" << hi << " Hz";
  if (strongest && strongest->stage == "fixity") r << "; the support fixity the shaker records give is far from the spring test's";
  loc.region = r.str();
  return loc;
}

// The front end's hooks (DiagnosisOptions::progress and cancel): the steps done, counted
// against the steps the run will take, reported one at a time from whichever thread did
// one; the cancel flag is polled at every step.
class Steps {
 public:
  explicit Steps(const DiagnosisOptions& o) : o_(o) {}
  void setTotal(long total) { total_ = total; }
  void addToTotal(long more) {
    std::lock_guard<std::mutex> lock(mutex_);
    total_ += more;
  }
  void checkCancel() const {
    if (o_.cancel && o_.cancel->load()) throw DiagnosisCancelled();
  }
  void done(const std::string& what, long steps = 1) {
    checkCancel();
    if (!o_.progress) return;
    std::lock_guard<std::mutex> lock(mutex_);
    done_ += steps;
    o_.progress(total_ > 0 ? std::min(1.0, static_cast<double>(done_) / static_cast<double>(total_)) : 0.0, what);
  }

 private:
  const DiagnosisOptions& o_;
  std::mutex mutex_;
  long done_ = 0, total_ = 0;
};

// Runs fn(0), ..., fn(n - 1) on `jobs` threads; the first exception any call threw is
// rethrown once all have stopped.
void parallelFor(size_t n, int jobs, const std::function<void(size_t)>& fn) {
  std::atomic<size_t> next{0};
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto worker = [&] {
    for (size_t i = next++; i < n; i = next++) {
      try {
        fn(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failureMutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < jobs; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

// The ranking of hypotheses: significant first; then those whose fit did not end on a
// search bound (one that did is pushing outside the plausible range); then by held-out
// shrink; then by the information criterion's gain.
bool ranksBefore(const CandidateResult& a, const CandidateResult& b) {
  if (a.significant != b.significant) return a.significant;
  if (a.atBound.empty() != b.atBound.empty()) return a.atBound.empty();
  if (a.heldoutShrinkPct != b.heldoutShrinkPct) return a.heldoutShrinkPct > b.heldoutShrinkPct;
  return a.bic - a.bicBaseline < b.bic - b.bicBaseline;
}

// Of two evaluations of one hypothesis (its effects fitted freely to the shaker records, or
// the rig changes first to the static and impact tests), the one that explains more: the
// significant one, then the one that leaves fewer stages open (a free fit that trades a
// sensor mass against support_kr can shrink every stage by a large ratio and still leave one
// far from its floor), then by rank.
bool explainsBetter(const CandidateResult& a, const CandidateResult& b) {
  if (a.significant != b.significant) return a.significant;
  if (a.openAfter.size() != b.openAfter.size()) return a.openAfter.size() < b.openAfter.size();
  return ranksBefore(a, b);
}

}  // namespace

std::vector<std::string> DiagnosisReport::allWarnings() const {
  std::vector<std::string> all = warnings;
  for (const auto* list : {&candidates, &pairs})
    for (const CandidateResult& c : *list) all.insert(all.end(), c.warnings.begin(), c.warnings.end());
  return all;
}

DiagnosisReport diagnose(const Session& s, const DiagnosisOptions& o) {
  if (!s.identification) throw InputError("session.json", "the session has no identification block");
  if (o.folds < 2) throw InputError("--folds", "needs at least 2 folds (got " + std::to_string(o.folds) + ")");
  const IdentificationSpec& id = *s.identification;
  DiagnosisReport rep;
  const Library lib = candidateLibrary(s, o.effects);
  rep.notTested = lib.notTested;
  Steps steps(o);
  {
    // Records read, the baseline's fits (all records, each fold, each record) and map, and
    // per candidate its folds and the fit on all records (one step when it is rig-only).
    long selected = 0;
    for (const DynamicTestSpec& t : s.dynamicTests)
      selected += o.records.empty() || std::find(o.records.begin(), o.records.end(), t.label) != o.records.end();
    const long folds = std::max(1L, std::min(static_cast<long>(o.folds), selected));
    long total = selected > 0 ? selected + 2 + folds + selected : 0;
    for (const Candidate& c : lib.candidates) total += c.affects(Stage::Dynamic) && selected > 0 ? folds + 1 : 1;
    steps.setTotal(total);
  }

  // --- Data of every stage.
  const StageData sd = stageData(s, rep.notes);
  Dynamic dyn;
  dyn.session = &s;
  dyn.lo = id.bandLowHz, dyn.hi = id.bandHighHz;
  if (o.fitIterations < 1) throw InputError("diagnosis options", "fitIterations must be at least 1");
  dyn.fitIterations = o.fitIterations;
  for (const UnknownBounds& b : id.unknowns) {
    if (b.name == "support_kr") dyn.kr = {b.name, b.min, b.max};
    if (b.name == "alpha") dyn.alpha = {b.name, b.min, b.max};
    if (b.name == "beta") dyn.beta = {b.name, b.min, b.max};
  }
  for (const ident::Unknown* u : {&dyn.kr, &dyn.alpha, &dyn.beta})
    if (u->name.empty()) throw InputError("session.json identification.unknowns", "the diagnosis needs bounds for support_kr, alpha and beta");
  const SubstructureSpec& ss = id.substructure;
  const std::optional<double> sessionKr = s.rig.legs.at(static_cast<size_t>(ss.leg)).support.kr;
  dyn.krStatic = sd.springKr ? sd.springKr->first : sessionKr.value_or(0.0);
  rep.supportKrStatic = dyn.krStatic;
  // A session without shaker records (static and impact tests only) has no dynamic stage.
  const bool haveDynamic = !s.dynamicTests.empty();
  if (haveDynamic) {
    dyn.plan = acq::planSubstructureSensors(s);
    if (dyn.plan.force < 0)
      throw InputError("session.json channels", "the diagnosis needs the hull force channel (quantity \"force\") as its instrument");
    ResidualOptions ro = o.residual;
    ro.skipSeconds = id.skipSeconds;
    for (const size_t i : acq::shakerRecordIndices(s, {o.records.begin(), o.records.end()})) {
      dyn.records.emplace_back(acq::loadSubstructureRecord(s, i, dyn.plan), ro);
      steps.done("read shaker record " + s.dynamicTests[i].label);
    }
    if (dyn.records.size() < 2)
      throw InputError("session.json dynamic_tests", "the diagnosis needs at least 2 shaker records to hold some out (found " +
                                                         std::to_string(dyn.records.size()) + ")");
    dyn.base = std::make_shared<ident::ReducedSubstructure>(buildSessionModel(s), ss.leg, ss.interfaceHeight, acq::internalOutputs(s, dyn.plan));
    Session refined = s;
    refined.rig.maxElementLength *= 0.5;
    dyn.fine = std::make_shared<ident::ReducedSubstructure>(buildSessionModel(refined), ss.leg, ss.interfaceHeight, acq::internalOutputs(s, dyn.plan));
  } else {
    rep.notes.push_back("the session has no shaker records: the dynamic stage is not diagnosed");
  }
  const int nrec = static_cast<int>(dyn.records.size());
  const int K = std::max(1, std::min(o.folds, nrec));
  const auto folds = makeFolds(nrec, K, o.seed);

  ident::SubstructureParameters start;
  start.supportKr = sessionKr.value_or(0.5 * (dyn.kr.min + dyn.kr.max));
  if (s.rig.damping.type == DampingSpec::Type::Rayleigh) start.alpha = s.rig.damping.alpha, start.beta = s.rig.damping.beta;
  if (start.alpha <= 0.0 && start.beta <= 0.0) start.alpha = 0.5 * (dyn.alpha.min + dyn.alpha.max), start.beta = 0.5 * (dyn.beta.min + dyn.beta.max);
  dyn.alphaRef = start.alpha, dyn.betaRef = start.beta;
  dyn.gMax = std::numeric_limits<double>::infinity();
  if (dyn.alphaRef > 0) dyn.gMax = std::min(dyn.gMax, dyn.alpha.max / dyn.alphaRef);
  if (dyn.betaRef > 0) dyn.gMax = std::min(dyn.gMax, dyn.beta.max / dyn.betaRef);
  if (haveDynamic) dyn.gMin = dampingFloor(dyn, start);
  std::vector<ident::SubstructureParameters> starts{start};
  for (double f : {0.1, 0.9}) {
    ident::SubstructureParameters p = start;
    p.supportKr = fromUnit(f, dyn.kr);
    starts.push_back(p);
  }

  // --- Baseline: the session's model identified on all records (from a few starts), then
  // on the training records of each fold (from that solution).
  const Layout baseLayout{};
  std::vector<int> allRecs(static_cast<size_t>(nrec));
  std::iota(allRecs.begin(), allRecs.end(), 0);
  FitResult baseAll;
  baseAll.p = start;
  std::vector<FitResult> baseFold;
  GapSums baseHeld;
  StageGap dynStage;
  dynStage.stage = "dynamic";
  if (haveDynamic) {
  baseAll = fitDynamic(dyn, allRecs, baseLayout, {}, starts, {});
  const auto noteBaseline = [&](const FitResult& fit, const std::string& what) {
    if (const std::string n = convergenceNote(fit, "baseline, " + what); !n.empty()) rep.warnings.push_back(n);
  };
  noteBaseline(baseAll, "every record");
  if (const double g = dampingScale(dyn, baseAll.p); g <= dyn.gMin * (1.0 + 1e-6) && dyn.gMin > 0)
    rep.warnings.push_back("baseline, every record: the damping ends on its floor (" + fmt(g) + " x the session's alpha and beta), the least at which the "
                           "prediction of a record holds; the records ask for less, as a phase lag the model lacks can make them (the gyro's "
                           "low-pass did on the virtual lab)");
  steps.done("baseline: identified on every record");
  {
    std::shared_ptr<ident::ReducedSubstructure> keep;
    const DynamicPrediction pred = dyn.prediction({}, baseAll.p, keep);
    DynamicPrediction finer = pred;
    finer.model = dyn.fine.get();
    for (const auto& r : dyn.records) {
      const ResidualSpectra sp = r.spectra(pred, dyn.lo, dyn.hi), sf = r.spectra(finer, dyn.lo, dyn.hi);
      Eigen::MatrixXd f(sp.Srr.rows(), sp.Srr.cols());
      for (Eigen::Index j = 0; j < f.rows(); ++j)
        for (Eigen::Index i = 0; i < f.cols(); ++i) f(j, i) = std::norm(sp.Srf(j, i) - sf.Srf(j, i));
      dyn.modelFormOf.push_back(f);
    }
  }
  for (int f = 0; f < K; ++f) {
    const auto train = complement(nrec, folds[static_cast<size_t>(f)]);
    baseFold.push_back(fitDynamic(dyn, train, baseLayout, {}, {baseAll.p}, {}));
    noteBaseline(baseFold.back(), "training records of fold " + std::to_string(f + 1));
    baseHeld.add(dynamicGap(dyn, folds[static_cast<size_t>(f)], {}, baseFold.back().p));
    steps.done("baseline: fold " + std::to_string(f + 1) + " of " + std::to_string(K));
  }
  rep.supportKrBefore = baseAll.p.supportKr;
  rep.supportKrBeforeStdError = baseAll.krSe;
  rep.alphaBefore = baseAll.p.alpha, rep.betaBefore = baseAll.p.beta;
  rep.dampingScaleFloor = dyn.gMin;
  // Per record: consistency of the fixity across the force signals.
  for (int r = 0; r < nrec; ++r) {
    std::vector<ident::SubstructureParameters> recordStarts{baseAll.p};
    recordStarts.insert(recordStarts.end(), starts.begin(), starts.end());
    const FitResult one = fitDynamic(dyn, {r}, baseLayout, {}, recordStarts, {});
    noteBaseline(one, "record " + std::to_string(r + 1));
    rep.recordKr.push_back(one.p.supportKr);
    rep.recordKrSe.push_back(one.krSe);
    steps.done("baseline: record " + std::to_string(r + 1) + " of " + std::to_string(nrec));
  }
  {
    double sw = 0, swx = 0;
    for (int r = 0; r < nrec; ++r)
      if (rep.recordKrSe[static_cast<size_t>(r)] > 0) {
        const double w = 1.0 / std::pow(rep.recordKrSe[static_cast<size_t>(r)], 2);
        sw += w, swx += w * rep.recordKr[static_cast<size_t>(r)];
      }
    const double mean = sw > 0 ? swx / sw : 0.0;
    for (int r = 0; r < nrec; ++r)
      if (rep.recordKrSe[static_cast<size_t>(r)] > 0)
        rep.krScatterChi2 += std::pow((rep.recordKr[static_cast<size_t>(r)] - mean) / rep.recordKrSe[static_cast<size_t>(r)], 2), ++rep.krScatterDof;
    rep.krScatterDof = std::max(0, rep.krScatterDof - 1);
  }

  dynStage.measurements = static_cast<int>(baseHeld.terms);
  dynStage.gap = baseHeld.gap();
  dynStage.noiseFloor = baseHeld.noiseFloor();
  dynStage.z = baseHeld.medianZ();
  dynStage.significant = dynStage.z > o.significanceZ && dynStage.gap - dynStage.noiseFloor >= o.minDynamicExcess;
  dynStage.details.push_back("held-out records (" + std::to_string(K) + "-fold): relative force-transfer residual " + fmt(dynStage.gap) + " (each term weighed by its noise)" +
                             ", noise floor " + fmt(dynStage.noiseFloor) + "; z is the median over the records");
  rep.dynamicGap = dynStage.gap;
  rep.dynamicFloor = dynStage.noiseFloor;
  rep.map = gapMap(dyn, {}, baseAll.p, o.bandWidthHz, o.significanceZ, o.minDynamicExcess);
  steps.done("baseline: gap map");
  } else {
    rep.supportKrBefore = start.supportKr;
    dynStage.details.push_back("no shaker records");
  }
  const StageGap baseStatic = staticStage(s.rig, sd, o.significanceZ), baseImpact = impactStage(s.rig, sd, o.significanceZ);
  rep.stages = {baseStatic, baseImpact, dynStage};
  if (haveDynamic && sd.springKr) rep.stages.push_back(fixityStage(baseAll.p.supportKr, baseAll.krSe, sd, o.significanceZ));
  std::optional<PivotResolution> pivot;
  if (haveDynamic && sd.springKr) pivot = PivotResolution{sd.springKr->first, baseAll.p.supportKr, smallestFlaggedFixityShift(baseAll.krSe, sd, o.significanceZ)};
  rep.location = locate(s, rep.map, rep.stages, pivot);

  Baseline base;
  base.session = &s;
  base.options = &o;
  base.stageData = &sd;
  base.dynamic = &dyn;
  base.haveDynamic = haveDynamic;
  base.folds = folds;
  base.all = baseAll;
  base.fold = baseFold;
  base.stages = rep.stages;
  base.map = rep.map;
  base.stepDone = [&steps](const std::string& what) { steps.done(what); };
  // --- Candidates: independent of each other, so they run on `jobs` threads (the model,
  // the records and FFTW's execute are read-only and thread-safe; each fit owns its data).
  const int jobs = std::clamp(o.jobs, 1, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  // A rig change that both the shaker records and two or more static/impact measurements
  // see is also tried the other way round: fitted to those tests, with the shaker records
  // fitting only support_kr and the damping (one mode in the band lets a sensor mass or a
  // support joint trade against support_kr). The one that explains more is kept.
  std::vector<char> bothWays(lib.candidates.size(), 0);
  for (size_t i = 0; i < lib.candidates.size(); ++i)
    if (canFitRigStagesFirst(base, lib.candidates[i])) bothWays[i] = 1, steps.addToTotal(K + 1);
  rep.candidates.resize(lib.candidates.size());
  parallelFor(lib.candidates.size(), jobs, [&](size_t i) {
    steps.checkCancel();
    rep.candidates[i] = evaluateHypothesis(base, {&lib.candidates[i]});
    if (bothWays[i]) {
      CandidateResult turned = evaluateHypothesis(base, {&lib.candidates[i]}, nullptr, true);
      if (explainsBetter(turned, rep.candidates[i])) rep.candidates[i] = std::move(turned);
    }
    steps.done(lib.candidates[i].name() + ": done");
  });
  std::stable_sort(rep.candidates.begin(), rep.candidates.end(), ranksBefore);
  auto libraryCandidate = [&](const std::string& name) -> const Candidate* {
    for (const Candidate& c : lib.candidates)
      if (c.name() == name) return &c;
    return nullptr;
  };

  // --- Greedy pairs: when the best single candidate leaves a stage's gap open, the two best
  // are each fitted again together with every other candidate that changes a stage they
  // left open. (From the best alone, two effects that each explain half once led to the
  // wrong pair: a hull joint and a sensor mass ranked third and second behind a support
  // translation.) A best one is a validated candidate that shrinks the held-out gap at
  // all with its parameter inside its range.
  std::vector<const CandidateResult*> anchors;
  for (const CandidateResult& c : rep.candidates)
    if (anchors.size() < 2 && c.validated && !c.fittedOn.empty() && c.heldoutShrinkPct > 0.0 &&
        std::find(c.atBound.begin(), c.atBound.end(), c.parameter) == c.atBound.end())
      anchors.push_back(&c);
  const CandidateResult* best = anchors.empty() ? nullptr : anchors.front();
  const bool baselineGap = std::any_of(rep.stages.begin(), rep.stages.end(), [](const StageGap& g) { return g.significant; });
  if (baselineGap && best && !best->openAfter.empty()) {
    // A pair with a rig change that a single could fit to the static and impact tests first
    // is evaluated both ways too, keeping the one that explains more: the free shaker fit of a sensor
    // mass and a channel's skew traded the mass against support_kr as the single's did.
    struct PairJob {
      const Candidate *first, *second;
      AnchorStart start;
      bool bothWays = false;
    };
    std::vector<PairJob> pairJobs;
    long more = 0;
    for (const CandidateResult* a : anchors) {
      const Candidate* first = libraryCandidate(a->name());
      // Partners: the candidates that change a stage this effect left open (the fixity
      // stage is the shaker records' support_kr: whatever changes their fit changes it).
      auto changesOpenStage = [&](const Candidate& c) {
        return std::any_of(a->openAfter.begin(), a->openAfter.end(), [&](const std::string& st) {
          if (st == "static") return c.affects(Stage::Static) && hasData(Stage::Static, sd);
          if (st == "impact") return c.affects(Stage::Impact) && hasData(Stage::Impact, sd);
          return c.affects(Stage::Dynamic) && haveDynamic;
        });
      };
      auto tried = [&](const Candidate* c) {
        return std::any_of(pairJobs.begin(), pairJobs.end(), [&](const PairJob& j) { return j.first == c && j.second == first; });
      };
      for (const Candidate& c : lib.candidates) {
        if (&c == first || !changesOpenStage(c) || (!haveDynamic && !c.channel.empty()) || tried(&c)) continue;
        const bool bothWays = canFitRigStagesFirst(base, *first) || canFitRigStagesFirst(base, c);
        pairJobs.push_back({first, &c, {first, a->value, a->supportKrAfter}, bothWays});
        const long each = ((c.affects(Stage::Dynamic) || first->affects(Stage::Dynamic)) && haveDynamic) ? K + 1 : 1;
        more += bothWays ? 2 * each : each;
      }
    }
    steps.addToTotal(more);
    rep.pairs.resize(pairJobs.size());
    parallelFor(pairJobs.size(), jobs, [&](size_t i) {
      steps.checkCancel();
      const PairJob& j = pairJobs[i];
      rep.pairs[i] = evaluateHypothesis(base, {j.first, j.second}, &j.start);
      if (j.bothWays) {
        CandidateResult turned = evaluateHypothesis(base, {j.first, j.second}, &j.start, true);
        if (explainsBetter(turned, rep.pairs[i])) rep.pairs[i] = std::move(turned);
      }
      steps.done(rep.pairs[i].name() + ": done");
    });
    // A pair is named only when it explains significantly more than the best single
    // candidate, by the tests a single effect must pass against the baseline, applied to
    // what that candidate left: the held-out total lower by more than the significance
    // level and by at least minShrinkPct of that total; and it must leave no stage open
    // that the single closed (a second parameter that buys one stage's peaks with another's
    // held-out data is no second effect). The gain is taken on the total z, not on the
    // shrink percentage: a stage's ratio saturates (an impact z of 2.6e8 brought to 856 by
    // a hull joint and to 7 by the hull joint with the heavier hull both read 100%), and a
    // near-rigid second joint had gained more of the last 0.12% than the true pair.
    auto closedStaysClosed = [&](const CandidateResult& p) {
      return std::all_of(p.openAfter.begin(), p.openAfter.end(), [&](const std::string& st) {
        return std::find(best->openAfter.begin(), best->openAfter.end(), st) != best->openAfter.end();
      });
    };
    for (CandidateResult& p : rep.pairs)
      p.beatsSingle = p.significant && p.heldoutGap < best->heldoutGap - o.significanceZ &&
                      best->heldoutGap - p.heldoutGap >= 0.01 * o.minShrinkPct * best->heldoutGap && closedStaysClosed(p);
    // Of the pairs that beat it, the one that leaves the least held out unexplained first.
    std::stable_sort(rep.pairs.begin(), rep.pairs.end(), [](const CandidateResult& a, const CandidateResult& b) {
      if (a.beatsSingle != b.beatsSingle) return a.beatsSingle;
      if (a.beatsSingle) return a.heldoutGap < b.heldoutGap;
      return ranksBefore(a, b);
    });
  }

  // --- Verdict.
  auto& v = rep.verdict;
  v.supportKrBefore = rep.supportKrBefore;
  v.supportKrAfter = rep.supportKrBefore;
  bool anyGap = false;
  for (const StageGap& g : rep.stages)
    if (g.significant) anyGap = true, v.revealingStage = v.revealingStage.empty() ? g.stage : v.revealingStage;
  if (!anyGap) {
    v.effect = "none";
    v.sentence = "No gap: every stage agrees with the model within its noise floor.";
    const GapLocation& at = rep.location;
    if (at.stage == "dynamic" && !at.channels.empty()) {
      // The stages weigh the fit band only; the map also covers the rest up to Nyquist, where
      // a sensor's position shows (CH5 10 mm off: cells at 48 times their floor) but also
      // aliased modes the model does not carry (2-6 times in clean cases). Say so rather
      // than report agreement.
      double worst = 0.0, lo = 1e300, hi = 0.0;
      for (const MapCell& m : rep.map)
        if (m.significant && std::find(at.channels.begin(), at.channels.end(), m.channel) != at.channels.end()) {
          lo = std::min(lo, m.loHz), hi = std::max(hi, m.hiHz);
          if (m.noiseFloor > 0.0) worst = std::max(worst, m.gap / m.noiseFloor);
        }
      const bool outside = lo >= dyn.hi || hi <= dyn.lo;
      v.sentence = "No stage disagrees with the model beyond its noise floor, so no effect is claimed. The gap map does, on " +
                   joined(at.channels) + " in cells between " + fmt(lo) + " and " + fmt(hi) + " Hz (up to " + fmt(worst) + " times the floor)" +
                   (outside ? ", outside the " + fmt(dyn.lo) + "-" + fmt(dyn.hi) + " Hz band the stages weigh" : "") +
                   ": a model error there, or modes the model does not carry, that the fits do not test.";
    }
    return rep;
  }
  // What is named must close something: bring at least one stage that disagrees to its
  // noise floor on held-out data. A significant shrink of the total that leaves every such
  // stage open (20% by a sensor mass and a lighter hull, with support_kr on its bound, for a
  // friction the library does not hold) is no explanation.
  auto closesAStage = [&](const CandidateResult& c) { return detail::closesAStage(c, rep.stages); };
  const auto named = std::find_if(rep.pairs.begin(), rep.pairs.end(), [&](const CandidateResult& p) { return p.beatsSingle && closesAStage(p); });
  if (named != rep.pairs.end()) {
    const CandidateResult& p = *named;
    v.effect = p.name();
    v.heldoutShrinkPct = p.heldoutShrinkPct;
    v.supportKrAfter = p.supportKrAfter;
    rep.location.explainedAt = whereItActs(*libraryCandidate(p.first().name()), s) + "; and " + whereItActs(*libraryCandidate(p.also.front().name()), s);
    // Pairs that explain the data equally, and a stage one changes and the other does not.
    auto changes = [&](const CandidateResult& c, Stage st) {
      const Candidate* a = libraryCandidate(c.first().name());
      const Candidate* b = libraryCandidate(c.also.front().name());
      return (a && a->affects(st)) || (b && b->affects(st));
    };
    const double tol = 100.0 * o.significanceZ / std::max(p.heldoutBefore, 1e-9);
    for (const CandidateResult& q : rep.pairs) {
      if (&q == &p || !q.beatsSingle || std::abs(q.heldoutShrinkPct - p.heldoutShrinkPct) > tol) continue;
      v.equallyLikely.push_back(q.name());
      for (Stage st : {Stage::Dynamic, Stage::Impact, Stage::Static})
        if (changes(p, st) != changes(q, st) && !v.discriminatingMeasurement)
          v.discriminatingMeasurement = std::string("the ") + toString(st) + " test: " + (changes(p, st) ? p.name() : q.name()) +
                                        " changes it, " + (changes(p, st) ? q.name() : p.name()) + " does not";
    }
    if (!v.equallyLikely.empty() && !v.discriminatingMeasurement)
      v.discriminatingMeasurement = "none of the stages tells them apart: a sensor at the location where their mode-shape changes differ";
    const CandidateResult& single = *best;
    auto with = [](const EffectFit& e) { return e.name() + " (" + e.parameter + " = " + fmt(e.value) + (e.unit.empty() ? "" : " " + e.unit) + ")"; };
    std::ostringstream sent;
    sent << "The gap (" << v.revealingStage << " stage) is explained by two effects together, "
         << with(p.first()) << " and " << with(p.also.front())
         << ": no single candidate closes it (" << single.name() << " alone shrinks the held-out gap by " << fmt(single.heldoutShrinkPct)
         << "% and leaves the " << joined(single.openAfter) << " stage" << (single.openAfter.size() > 1 ? "s" : "")
         << " open); together they shrink it by " << fmt(p.heldoutShrinkPct) << "%";
    if (p.supportKrAfter > 0) sent << " and the support fixity becomes " << fmt(p.supportKrAfter) << " N m/rad";
    sent << ".";
    if (!v.equallyLikely.empty()) sent << " Equally consistent with the data: " << joined(v.equallyLikely) << "; to tell them apart: " << *v.discriminatingMeasurement << ".";
    v.sentence = sent.str();
    return rep;
  }
  const CandidateResult* top = rep.candidates.empty() || !rep.candidates.front().significant ? nullptr : &rep.candidates.front();
  if (top && !closesAStage(*top)) {
    v.effect = "unexplained";
    v.sentence = "The " + v.revealingStage + " stage disagrees with the model. The best candidate, " + top->name() +
                 ", shrinks the held-out gap by " + fmt(top->heldoutShrinkPct) + "% but leaves every stage that disagrees open (" +
                 joined(top->openAfter) + "), so no effect is claimed.";
    return rep;
  }
  if (!top) {
    v.effect = "unexplained";
    v.sentence = "The " + v.revealingStage + " stage disagrees with the model, but no candidate effect shrinks the gap on held-out data significantly.";
    // Candidates that fit the data they were given but had nothing held out to check them
    // on (a static test alone): name them and the test that would.
    std::vector<const Candidate*> fitting;
    for (const CandidateResult& c : rep.candidates)
      if (!c.validated && !c.fittedOn.empty() && c.atBound.empty() && c.trainGap <= 1.0 + o.significanceZ * std::sqrt(2.0))
        if (const Candidate* lc = libraryCandidate(c.name())) fitting.push_back(lc), v.equallyLikely.push_back(c.name());
    if (!fitting.empty()) {
      std::string tests;
      for (Stage st : {Stage::Impact, Stage::Dynamic}) {
        const bool data = st == Stage::Dynamic ? haveDynamic : hasData(st, sd);
        if (data) continue;
        std::vector<std::string> changes, keeps;
        for (const Candidate* c : fitting) (c->affects(st) ? changes : keeps).push_back(c->name());
        if (changes.empty()) continue;
        tests += std::string(tests.empty() ? "" : "; ") + (st == Stage::Impact ? "an impact test (natural frequencies)" : "shaker records below the interface");
        if (!keeps.empty()) {
          tests += ", which ";
          tests += joined(changes);
          tests += " would change and ";
          tests += joined(keeps);
          tests += " would not";
        }
      }
      if (!tests.empty()) v.discriminatingMeasurement = tests;
      v.sentence += " " + joined(v.equallyLikely) + " each reproduce it, with no held-out data to check them" +
                    (tests.empty() ? "." : "; the measurement that would: " + tests + ".");
    }
    return rep;
  }
  v.effect = top->name();
  v.heldoutShrinkPct = top->heldoutShrinkPct;
  v.supportKrAfter = top->supportKrAfter;
  const Candidate* topC = libraryCandidate(top->name());
  if (topC) rep.location.explainedAt = whereItActs(*topC, s);
  for (const CandidateResult& c : rep.candidates) {
    if (&c == top || !c.significant) continue;
    const double tol = 100.0 * o.significanceZ / std::max(top->heldoutBefore, 1e-9);
    if (std::abs(c.heldoutShrinkPct - top->heldoutShrinkPct) <= tol) v.equallyLikely.push_back(c.name());
  }
  for (const std::string& name : v.equallyLikely) {
    if (!topC || topC->channel.empty() || v.discriminatingMeasurement) continue;
    if (name.rfind(topC->effect + "(", 0) == 0)
      v.discriminatingMeasurement = "a shaker record repeated with the sensors of " + name + " and " + topC->name() +
                                    " swapped between their scope inputs: a channel's own effect follows the scope channel";
    else if (name.size() > topC->channel.size() + 2 && name.substr(name.size() - topC->channel.size() - 2) == "(" + topC->channel + ")")
      v.discriminatingMeasurement = "the frequency response of " + topC->channel + " on its own (against a reference sensor, or a shaker "
                                    "record with more energy outside the band): a delay's phase grows in proportion to frequency, a "
                                    "low-pass filter's phase levels off and its gain drops";
  }
  if (!v.equallyLikely.empty() && topC) {
    // A stage one of them changes and the other does not tells them apart.
    for (const Candidate& c : lib.candidates) {
      if (std::find(v.equallyLikely.begin(), v.equallyLikely.end(), c.name()) == v.equallyLikely.end()) continue;
      for (Stage st : {Stage::Dynamic, Stage::Impact, Stage::Static})
        if (c.affects(st) != topC->affects(st) && !v.discriminatingMeasurement) {
          const bool data = st == Stage::Dynamic ? nrec > 0 : hasData(st, sd);
          v.discriminatingMeasurement = std::string(data ? "the " : "a new ") + toString(st) + " test" +
                                        (st == Stage::Dynamic ? " (shaker records below the interface)" : "") + ": " +
                                        (c.affects(st) ? c.name() : topC->name()) + " changes it, " +
                                        (c.affects(st) ? topC->name() : c.name()) + " does not";
        }
    }
    if (!v.discriminatingMeasurement) v.discriminatingMeasurement = "none of the stages tells them apart: a sensor at the location where their mode-shape changes differ";
  }
  std::ostringstream sent;
  sent << "The gap (" << v.revealingStage << " stage) is explained by " << top->name() << " with " << top->parameter << " = " << fmt(top->value)
       << (top->unit.empty() ? "" : " " + top->unit) << ": the held-out gap shrinks by " << fmt(top->heldoutShrinkPct) << "%";
  if (top->supportKrAfter > 0) sent << " and the support fixity becomes " << fmt(top->supportKrAfter) << " N m/rad";
  sent << ".";
  if (!v.equallyLikely.empty()) {
    sent << " Equally consistent with the data: ";
    sent << joined(v.equallyLikely);
    sent << "; to tell them apart: " << *v.discriminatingMeasurement << ".";
  }
  v.sentence = sent.str();
  return rep;
}

}  // namespace spud::diag