#pragma once
// The Identification page's work, off the GUI thread: the session's records identified in
// the chosen domains by the same setup as `spudlab-cli identify`
// (acquisition/substructure/session_identification.h), `jobs` records at a time as
// `identify --jobs` runs them, the cores split between them. The worker posts what it learns
// into an IdentificationProgress, a mutex-guarded mailbox; the page empties it on a 10 Hz
// timer. The worker never waits for the GUI and the GUI never waits for the worker: a
// generation costs the search one short locked append, and the response overlay is
// recomputed at most twice a second (about a millisecond each).
#include <QString>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "app/plot/identification_figures.h"
#include "core/identification/identify.h"
#include "core/session/session.h"

namespace spud::gui {

struct IdentificationSettings {
  bool time = true, frequency = true;
  std::vector<std::string> records;  // labels; empty: all
  bool pool = false;                 // the chosen records fitted together, one result per domain (identifyRecords)
  // Damage detection (thesis 3.4, 4.4): by domain ("time", "frequency"), the undamaged
  // state's mean parameters, which start that domain's search (IdentifyOptions::startFrom).
  std::map<std::string, ident::SubstructureParameters> undamaged;
  ident::Optimizer optimizer = ident::Optimizer::Ssrm;
  int runs = 15, generations = 100;  // SSRM's budget; the library optimisers get runs x generations generations
  unsigned long long seed = 1;
  int jobs = 1;  // records identified at once, and the cores they share
};

// One finished record.
struct IdentifiedRecord {
  QString domain;  // "time" or "frequency"
  ident::RecordIdentification result;
  double reference = 0.0;  // the rig's support_kr (static test)
  // Wall time of the record's identification and the part of it spent posting progress
  // (generation samples, overlays): the live plots' cost to the search.
  double seconds = 0.0, progressSeconds = 0.0;
};

class IdentificationProgress {
 public:
  struct Update {
    std::vector<plot::GenerationSample> generations;  // since the last take
    bool newRecord = false;                            // generations start a new record: clear the history
    plot::IdentificationHistory header;                // record name, unknowns, generations per run
    std::optional<plot::ResponseOverlay> overlay;      // the latest one, if any arrived
    std::vector<IdentifiedRecord> results;             // since the last take
    std::vector<QString> warnings;
    double fraction = 0.0;                             // of all generations of the job
    QString stage;
    long generationsTotal = 0;                         // received over the job
  };
  // Worker side.
  void beginRecord(const plot::IdentificationHistory& header);
  void addGeneration(plot::GenerationSample s, double fraction);
  void setOverlay(plot::ResponseOverlay o);
  void addResult(IdentifiedRecord r);
  void addWarning(const QString& w);
  void setStage(const QString& stage, double fraction);
  // GUI side: what arrived since the previous call.
  Update take();

 private:
  std::mutex mutex_;
  Update pending_;
  long total_ = 0;
};

// Runs the whole identification; returns within one GA generation (leaving the finished
// records posted) once `cancelled` returns true. Results are posted in the order of the
// records (the time domain's first) and the live plots follow the first unfinished one,
// whatever order the records finish in. Throws the setup's InputError before any
// computation.
void runIdentification(const Session& session, const IdentificationSettings& settings, IdentificationProgress& progress,
                       const std::function<bool()>& cancelled);

}  // namespace spud::gui
