#include "app/gui/identification_run.h"

#include <chrono>
#include <map>
#include <memory>
#include <set>

#include "acquisition/substructure/session_identification.h"
#include "core/identification/objectives.h"
#include "core/util/error.h"

namespace spud::gui {

void IdentificationProgress::beginRecord(const plot::IdentificationHistory& header) {
  std::lock_guard lock(mutex_);
  pending_.generations.clear();  // a new record's history replaces what the GUI has not drawn yet
  pending_.newRecord = true;
  pending_.header = header;
  pending_.overlay.reset();
}

void IdentificationProgress::addGeneration(plot::GenerationSample s, double fraction) {
  std::lock_guard lock(mutex_);
  pending_.generations.push_back(std::move(s));
  pending_.fraction = fraction;
  ++total_;
}

void IdentificationProgress::setOverlay(plot::ResponseOverlay o) {
  std::lock_guard lock(mutex_);
  pending_.overlay = std::move(o);
}

void IdentificationProgress::addResult(IdentifiedRecord r) {
  std::lock_guard lock(mutex_);
  pending_.results.push_back(std::move(r));
}

void IdentificationProgress::addWarning(const QString& w) {
  std::lock_guard lock(mutex_);
  pending_.warnings.push_back(w);
}

void IdentificationProgress::setStage(const QString& stage, double fraction) {
  std::lock_guard lock(mutex_);
  pending_.stage = stage;
  pending_.fraction = fraction;
}

IdentificationProgress::Update IdentificationProgress::take() {
  std::lock_guard lock(mutex_);
  Update out = std::move(pending_);
  out.generationsTotal = total_;
  pending_ = Update{};
  pending_.fraction = out.fraction;  // fraction and stage persist until they change
  pending_.stage = out.stage;
  pending_.header = out.header;
  return out;
}

namespace {

// The measured response of the lowest internal sensor against the one simulated with `p`:
// 0.1 s of the fitted time history (time domain: more is a solid band at ~500 Hz), or the
// auto-PSD on the band lines (frequency domain).
class OverlayMaker {
 public:
  OverlayMaker(const ident::ReducedSubstructure& model, const ident::SubstructureRecord& rec,
               const ident::IdentifyOptions& opt, const QString& title)
      : title_(title) {
    if (opt.domain == ident::Domain::Time) {
      time_ = std::make_unique<ident::TimeDomainObjective>(model, rec, opt.objective);
      const Eigen::MatrixXd m = time_->measured();
      const Eigen::Index shown = std::min<Eigen::Index>(m.cols(), static_cast<Eigen::Index>(0.1 * rec.sampleRate));
      const double t0 = static_cast<double>(std::llround(opt.objective.skipSeconds * rec.sampleRate)) / rec.sampleRate;
      for (Eigen::Index j = 0; j < shown; ++j) x_.push_back(t0 + static_cast<double>(j) / rec.sampleRate);
      for (Eigen::Index j = 0; j < shown; ++j) measured_.push_back(m(0, j));
    } else {
      freq_ = std::make_unique<ident::FrequencyDomainObjective>(model, rec, opt.objective);
      const Eigen::MatrixXd m = freq_->measuredPsd();
      const Eigen::VectorXd& f = freq_->frequencyHz();
      x_.assign(f.data(), f.data() + f.size());
      for (Eigen::Index j = 0; j < m.cols(); ++j) measured_.push_back(m(0, j));
    }
  }

  plot::ResponseOverlay make(const ident::SubstructureParameters& p) const {
    plot::ResponseOverlay o;
    o.title = title_;
    o.frequency = freq_ != nullptr;
    o.yLabel = o.frequency ? "PSD, lowest internal sensor ((m/s^2)^2/Hz)" : "acceleration, lowest internal sensor (m/s^2)";
    o.x = x_;
    o.measured = measured_;
    const Eigen::MatrixXd s = freq_ ? freq_->simulatedPsd(p) : time_->simulated(p);
    for (std::size_t j = 0; j < x_.size(); ++j) o.simulated.push_back(s(0, static_cast<Eigen::Index>(j)));
    return o;
  }

 private:
  QString title_;
  std::unique_ptr<ident::TimeDomainObjective> time_;
  std::unique_ptr<ident::FrequencyDomainObjective> freq_;
  std::vector<double> x_, measured_;
};

}  // namespace

void runIdentification(const Session& session, const IdentificationSettings& st, IdentificationProgress& progress,
                       const std::function<bool()>& cancelled) {
  std::vector<std::pair<ident::Domain, QString>> domains;
  if (st.time) domains.emplace_back(ident::Domain::Time, "time");
  if (st.frequency) domains.emplace_back(ident::Domain::Frequency, "frequency");
  if (domains.empty()) throw InputError("Identification", "choose the time domain, the frequency domain or both");
  progress.setStage("building the substructure model", 0.0);
  const acq::SessionIdentification setup(session);
  for (const std::string& w : setup.setupWarnings()) progress.addWarning(QString::fromStdString(w));
  const std::vector<std::size_t> chosen = setup.recordIndices({st.records.begin(), st.records.end()});
  const std::vector<ident::Unknown>& unknowns = setup.unknowns();

  // What one identification fits: each chosen record, or all of them together.
  std::vector<std::vector<std::size_t>> groups;
  if (st.pool) groups.push_back(chosen);
  else
    for (std::size_t index : chosen) groups.push_back({index});
  const long perIdentification = static_cast<long>(st.runs) * st.generations;
  const double total = static_cast<double>(perIdentification) * static_cast<double>(groups.size() * domains.size());
  long before = 0;  // generations of the records already done
  std::map<std::size_t, acq::LoadedRecord> loaded;  // each record imported once for both domains
  for (const auto& [domain, domainName] : domains) {
    ident::IdentifyOptions opt = setup.options(domain);
    opt.optimizer = st.optimizer;
    if (const auto u = st.undamaged.find(domainName.toStdString()); u != st.undamaged.end()) opt.startFrom = {u->second};
    opt.ga.runs = st.runs;
    opt.ga.generations = st.generations;
    opt.ga.seed = st.seed;
    opt.ga.threads = st.jobs;
    if (const std::string e = opt.ga.validate(); !e.empty()) throw InputError("Identification", e);
    for (const std::vector<std::size_t>& group : groups) {
      if (cancelled()) return;
      std::vector<std::string> labels;
      for (std::size_t index : group) labels.push_back(session.dynamicTests[index].label);
      const QString label = QString::fromStdString(ident::jointLabel(labels));
      progress.setStage(QString("%1, %2 domain: importing").arg(label, domainName), before / total);
      std::vector<const ident::SubstructureRecord*> recs;
      for (std::size_t index : group) {
        auto it = loaded.find(index);
        if (it == loaded.end()) {
          it = loaded.emplace(index, setup.load(index)).first;
          for (const std::string& w : it->second.warnings) progress.addWarning(QString::fromStdString(w));
        }
        recs.push_back(&it->second.record);
      }
      const ident::SubstructureRecord& rec = *recs.front();  // the overlay shows the first

      plot::IdentificationHistory header;
      header.record = QString("%1, %2 domain").arg(label, domainName);
      for (const ident::Unknown& u : unknowns) header.unknowns.push_back(QString("%1 (%2)").arg(QString::fromStdString(u.name), QString::fromLatin1(ident::unknownUnit(u.name))));
      // The library optimisers make one run of runs x generations generations.
      header.generationsPerRun = st.optimizer == ident::Optimizer::Ssrm ? st.generations : perIdentification;
      progress.beginRecord(header);
      const OverlayMaker overlay(setup.model(), rec, opt, header.record);
      progress.setStage(QString("%1: searching").arg(header.record), before / total);

      using Clock = std::chrono::steady_clock;
      const auto started = Clock::now();
      auto lastOverlay = started - std::chrono::seconds(1);
      double posting = 0.0;
      const ident::ProgressFn onGeneration = [&](const ident::GenerationReport& g) {
        const auto entered = Clock::now();
        plot::GenerationSample s;
        s.run = g.run;
        s.generation = g.generation;
        s.bestFitness = g.bestFitness;
        s.meanFitness = g.meanFitness;
        for (std::size_t k = 0; k < unknowns.size(); ++k) {
          const ident::Unknown& u = unknowns[k];
          const auto i = static_cast<Eigen::Index>(k);
          s.best.push_back(u.min + g.best[i] * (u.max - u.min));
          s.lo.push_back(u.min + g.limits.lo[i] * (u.max - u.min));
          s.hi.push_back(u.min + g.limits.hi[i] * (u.max - u.min));
        }
        const long done = before + static_cast<long>(g.run - 1) * header.generationsPerRun + g.generation;
        progress.addGeneration(std::move(s), done / total);
        if (entered - lastOverlay > std::chrono::milliseconds(500)) {
          lastOverlay = entered;
          try {
            progress.setOverlay(overlay.make(ident::parametersFromGenes(g.best, setup.start(), unknowns)));
          } catch (const NumericalError&) {
            // an unphysical best early in a run: keep the previous overlay
          }
        }
        posting += std::chrono::duration<double>(Clock::now() - entered).count();
        return !cancelled();
      };
      const ident::RecordIdentification r = ident::identifyRecords(setup.model(), recs, setup.start(), unknowns, opt, onGeneration);
      if (r.cancelled || cancelled()) return;
      for (const std::string& w : r.warnings) progress.addWarning(QString::fromStdString(w));
      progress.setOverlay(overlay.make(r.parameters));
      progress.addResult({domainName, r, setup.start().supportKr, std::chrono::duration<double>(Clock::now() - started).count(), posting});
      before += perIdentification;
    }
  }
  progress.setStage("done", 1.0);
}

}  // namespace spud::gui
