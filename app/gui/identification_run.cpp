#include "app/gui/identification_run.h"

#include <atomic>
#include <chrono>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "acquisition/substructure/session_identification.h"
#include "core/identification/objectives.h"
#include "core/util/error.h"
#include "core/util/parallel_indices.h"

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

// One identification of the job: a record (or the pooled records) in one domain.
struct Task {
  ident::IdentifyOptions opt;
  QString domainName;
  std::vector<std::size_t> group;  // session records
  plot::IdentificationHistory header;
  long generations = 0;  // of the whole identification: runs x generations
  long generationsDone = 0;
  // Until the task is the one the plots follow, its generations wait here, so that the
  // plots always show one whole history.
  std::vector<plot::GenerationSample> buffered;
  bool started = false, finished = false, watched = false;
  std::optional<IdentifiedRecord> result;
};

// Runs the tasks `jobs` at a time, in order, and keeps the page's view of them serial: the
// live plots follow the first unfinished task (then the next, with its whole history so
// far), and results are posted in task order whatever the finishing order, so the table
// reads as if the records ran one after another.
class ParallelIdentification {
 public:
  ParallelIdentification(const acq::SessionIdentification& setup, std::vector<Task> tasks, int jobs,
                         IdentificationProgress& progress, const std::function<bool()>& cancelled)
      : setup_(setup), tasks_(std::move(tasks)), progress_(progress), cancelled_(cancelled) {
    for (const Task& t : tasks_) total_ += static_cast<double>(t.generations);
    workers_ = std::max(1, std::min<int>(jobs, static_cast<int>(tasks_.size())));
    // Each record's result does not depend on its thread count, so splitting the cores
    // between records changes the time only.
    for (Task& t : tasks_) t.opt.ga.threads = std::max(1, jobs / workers_);
  }

  void run() {
    std::exception_ptr failure;
    try {
      forEachIndexInParallel(
          tasks_.size(), workers_,
          [this](std::size_t k) {
            try {
              identify(k);
            } catch (...) {
              stop_ = true;  // the others stop within a generation
              throw;
            }
          },
          [this] { return stop_.load(); });
    } catch (...) {
      failure = std::current_exception();
    }
    // Cancelled or failed: what finished is kept, in order.
    const std::lock_guard lock(mutex_);
    for (; posted_ < tasks_.size(); ++posted_)
      if (tasks_[posted_].finished) postFinished(tasks_[posted_]);
    if (failure) std::rethrow_exception(failure);
  }

 private:
  // The first unposted task, once started, is the one the plots follow.
  void watchFirstUnposted() {
    if (posted_ >= tasks_.size()) return;
    Task& t = tasks_[posted_];
    if (!t.started || t.watched) return;
    t.watched = true;
    progress_.beginRecord(t.header);
    for (plot::GenerationSample& s : t.buffered) progress_.addGeneration(std::move(s), done_ / total_);
    t.buffered.clear();
    progress_.setStage(QString("%1: searching").arg(t.header.record), done_ / total_);
  }

  void postFinished(Task& t) {
    if (!t.watched) {  // finished before its turn: its history goes with its result
      progress_.beginRecord(t.header);
      for (plot::GenerationSample& s : t.buffered) progress_.addGeneration(std::move(s), done_ / total_);
    }
    progress_.addResult(std::move(*t.result));
  }

  const acq::LoadedRecord& load(std::size_t index) {
    const std::lock_guard lock(loadMutex_);  // not mutex_: an import must not hold up the others' progress
    auto it = loaded_.find(index);
    if (it == loaded_.end()) {
      it = loaded_.emplace(index, setup_.load(index)).first;
      for (const std::string& w : it->second.warnings) progress_.addWarning(QString::fromStdString(w));
    }
    return it->second;
  }

  void identify(std::size_t k) {
    Task& t = tasks_[k];
    if (cancelled_()) {
      stop_ = true;
      return;
    }
    std::vector<const ident::SubstructureRecord*> recs;
    for (std::size_t index : t.group) recs.push_back(&load(index).record);
    const OverlayMaker overlay(setup_.model(), *recs.front(), t.opt, t.header.record);  // the overlay shows the first record
    {
      const std::lock_guard lock(mutex_);
      t.started = true;
      watchFirstUnposted();
    }
    using Clock = std::chrono::steady_clock;
    const auto started = Clock::now();
    auto lastOverlay = started - std::chrono::seconds(1);
    double posting = 0.0;
    const std::vector<ident::Unknown>& unknowns = setup_.unknowns();
    const ident::ProgressFn onGeneration = [&](const ident::GenerationReport& g) {
      const auto entered = Clock::now();
      plot::GenerationSample s;
      s.run = g.run;
      s.generation = g.generation;
      s.bestFitness = g.bestFitness;
      s.meanFitness = g.meanFitness;
      for (std::size_t i = 0; i < unknowns.size(); ++i) {
        const ident::Unknown& u = unknowns[i];
        const auto e = static_cast<Eigen::Index>(i);
        s.best.push_back(u.min + g.best[e] * (u.max - u.min));
        s.lo.push_back(u.min + g.limits.lo[e] * (u.max - u.min));
        s.hi.push_back(u.min + g.limits.hi[e] * (u.max - u.min));
      }
      bool watched = false;
      {
        const std::lock_guard lock(mutex_);
        const long done = static_cast<long>(g.run - 1) * t.header.generationsPerRun + g.generation;
        done_ += static_cast<double>(done - t.generationsDone);
        t.generationsDone = done;
        watched = t.watched;
        if (watched) progress_.addGeneration(std::move(s), done_ / total_);
        else t.buffered.push_back(std::move(s));
      }
      // Only the task the plots follow draws the overlay; a task watched only from now
      // on draws it at its next generation. It stays watched until it finishes itself.
      if (watched && entered - lastOverlay > std::chrono::milliseconds(500)) {
        lastOverlay = entered;
        try {
          progress_.setOverlay(overlay.make(ident::parametersFromGenes(g.best, setup_.start(), unknowns)));
        } catch (const NumericalError&) {
          // an unphysical best early in a run: keep the previous overlay
        }
      }
      posting += std::chrono::duration<double>(Clock::now() - entered).count();
      return !cancelled_() && !stop_;
    };
    const ident::RecordIdentification r = ident::identifyRecords(setup_.model(), recs, setup_.start(), unknowns, t.opt, onGeneration);
    if (r.cancelled || cancelled_()) {
      stop_ = true;
      return;
    }
    for (const std::string& w : r.warnings) progress_.addWarning(QString::fromStdString(w));
    const std::lock_guard lock(mutex_);
    if (t.watched) progress_.setOverlay(overlay.make(r.parameters));
    t.result = IdentifiedRecord{t.domainName, r, setup_.start().supportKr, std::chrono::duration<double>(Clock::now() - started).count(), posting};
    t.finished = true;
    done_ += static_cast<double>(t.generations - t.generationsDone);
    t.generationsDone = t.generations;
    for (; posted_ < tasks_.size() && tasks_[posted_].finished; ++posted_) postFinished(tasks_[posted_]);
    watchFirstUnposted();
  }

  const acq::SessionIdentification& setup_;
  std::vector<Task> tasks_;
  IdentificationProgress& progress_;
  const std::function<bool()>& cancelled_;
  int workers_ = 1;
  double total_ = 0.0, done_ = 0.0;  // generations of the whole job
  std::mutex mutex_;                 // posted_, done_, the tasks' progress fields and the mailbox's order
  std::size_t posted_ = 0;           // tasks whose results are posted
  std::mutex loadMutex_;
  std::map<std::size_t, acq::LoadedRecord> loaded_;  // each record imported once for both domains, under loadMutex_
  std::atomic<bool> stop_{false};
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

  // What one identification fits: each chosen record, or all of them together; the time
  // domain's first, as the page lists them.
  std::vector<std::vector<std::size_t>> groups;
  if (st.pool) groups.push_back(chosen);
  else
    for (std::size_t index : chosen) groups.push_back({index});
  std::vector<Task> tasks;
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
      Task t;
      t.opt = opt;
      t.domainName = domainName;
      t.group = group;
      std::vector<std::string> labels;
      for (std::size_t index : group) labels.push_back(session.dynamicTests[index].label);
      t.header.record = QString("%1, %2 domain").arg(QString::fromStdString(ident::jointLabel(labels)), domainName);
      for (const ident::Unknown& u : setup.unknowns())
        t.header.unknowns.push_back(QString("%1 (%2)").arg(QString::fromStdString(u.name), QString::fromLatin1(ident::unknownUnit(u.name))));
      // The library optimisers make one run of runs x generations generations.
      t.header.generationsPerRun = st.optimizer == ident::Optimizer::Ssrm ? st.generations : static_cast<long>(st.runs) * st.generations;
      t.generations = static_cast<long>(st.runs) * st.generations;
      tasks.push_back(std::move(t));
    }
  }
  progress.setStage(QString("importing and searching %1 identification(s)").arg(tasks.size()), 0.0);
  ParallelIdentification(setup, std::move(tasks), st.jobs, progress, cancelled).run();
  if (!cancelled()) progress.setStage("done", 1.0);
}

}  // namespace spud::gui
