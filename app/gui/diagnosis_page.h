#pragma once
// Diagnosis page: the sim-to-real gap diagnosis of the document's session, the same core
// call as `spudlab-cli diagnose` (calibration/diagnosis/diagnosis.h) with the effects,
// folds and threads chosen here, in a background job with a progress bar and Cancel
// (the core's progress and cancel hooks). Results: the verdict sentence, the gap map
// (channel x band, the campaign report's figure), the stage summary and the candidate
// ranking. The diagnosis reads the session's records from its folder and uses the rig as
// edited here.
#include <QStringList>
#include <QWidget>
#include <atomic>
#include <memory>

#include <nlohmann/json.hpp>

#include "calibration/diagnosis/diagnosis.h"

class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace spud::gui {

class BackgroundJob;
class PlotWidget;
class SessionDocument;

class DiagnosisPage : public QWidget {
  Q_OBJECT
 public:
  explicit DiagnosisPage(SessionDocument* doc, QWidget* parent = nullptr);
  ~DiagnosisPage() override;  // cancels a running diagnosis (returns within one fit)

  // Options, as `diagnose --effects --folds --jobs`: the effects checked in the list.
  void setEffects(const QStringList& names);
  QStringList checkedEffects() const;
  void setFolds(int folds);
  void setJobs(int jobs);

  // Starts the diagnosis; false (and the reason on the status line) when it cannot start.
  bool start();
  void cancel();
  bool running() const;

  // The last finished diagnosis (null before one, after a failure or a new session) and
  // its JSON document (as `spudlab-cli diagnose --json` prints it, less options/elapsed).
  const diag::DiagnosisReport* report() const { return report_.get(); }
  const nlohmann::ordered_json* reportJson() const { return json_.get(); }

  BackgroundJob* job() const { return job_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }
  QProgressBar* progressBar() const { return progress_; }
  QLabel* verdictLabel() const { return verdict_; }
  PlotWidget* gapMap() const { return map_; }
  PlotWidget* beforeAfterPlot() const { return beforeAfter_; }
  QTableWidget* stageTable() const { return stages_; }
  QTableWidget* candidateTable() const { return candidates_; }
  QListWidget* effectList() const { return effects_; }
  QString statusText() const;

 signals:
  void finished(bool ok);

 private:
  struct Result {
    diag::DiagnosisReport report;
    nlohmann::ordered_json json;
  };
  void showResult(const Result& r);
  void showCandidate(int row);
  void clearResults();
  void sessionReplaced();
  void rigChanged();
  void setRunning(bool on);

  SessionDocument* doc_;
  BackgroundJob* job_;
  QListWidget* effects_;
  QSpinBox* folds_;
  QSpinBox* jobs_;
  QPushButton* run_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  QLabel* verdict_;
  QLabel* location_;
  PlotWidget* beforeAfter_;
  PlotWidget* map_;
  QTableWidget* stages_;
  QTableWidget* candidates_;
  QLabel* notes_;
  std::shared_ptr<diag::DiagnosisReport> report_;
  std::shared_ptr<nlohmann::ordered_json> json_;
  std::shared_ptr<Result> pending_;
  std::shared_ptr<std::atomic<bool>> cancelFlag_;  // the core's cancel hook for the running job
  bool discard_ = false;  // the session was replaced while running: drop the result
};

}  // namespace spud::gui
