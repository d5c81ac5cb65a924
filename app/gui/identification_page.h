#pragma once
// Identification page: the support fixity (and Rayleigh damping) identified from the
// session's shaker records in the time and/or the frequency domain, by the same setup as
// `spudlab-cli identify`, in a worker thread. While it runs: a progress bar with the time
// left, and live plots fed from the GA's generation reports (best and mean fitness, each
// unknown's best value inside the SSRM limits, the measured response against the one
// simulated with the current best), redrawn at 10 Hz. Cancel stops within one generation
// and keeps the records already finished. The results table gives each record's values
// with standard errors and bound hits, and per domain the study's two error measures.
#include <QComboBox>
#include <QElapsedTimer>
#include <QWidget>
#include <map>
#include <memory>

#include "app/gui/identification_run.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QTimer;

namespace spud::gui {

class BackgroundJob;
class PlotWidget;
class SessionDocument;

class IdentificationPage : public QWidget {
  Q_OBJECT
 public:
  explicit IdentificationPage(SessionDocument* doc, QWidget* parent = nullptr);

  // The problem (session settings, undoable edits of the document): which unknowns are
  // searched within which bounds, and the band. Each returns whether the edit was applied;
  // a refused one leaves the status line naming the field.
  bool setUnknown(const std::string& name, bool searched, double min, double max);
  bool setBand(double lowHz, double highHz);
  // identification.noise_window_s (begin = end: none), an undoable session edit.
  bool setNoiseWindow(double beginSeconds, double endSeconds);

  // Settings as the form holds them; setSettings fills the form (tests, quick checks).
  IdentificationSettings settings() const;
  void setSettings(const IdentificationSettings& s);

  // Starts on the document's session as it is now (unsaved edits included: the run works
  // on a copy); false, with the reason on the status line, when a run is going.
  bool start();
  void cancel();
  bool running() const;

  BackgroundJob* job() const { return job_; }
  PlotWidget* fitnessPlot() const { return fitness_; }
  PlotWidget* parameterPlot() const { return parameters_; }
  PlotWidget* overlayPlot() const { return overlay_; }
  QTableWidget* resultsTable() const { return table_; }
  QString statusText() const;
  QString summaryText() const;
  long generationsReceived() const { return generationsReceived_; }
  const std::vector<IdentifiedRecord>& results() const { return results_; }
  // Damage detection: the results' mean parameters per domain become the undamaged state.
  // It stays when another session is opened (the damaged state's), starts the next runs'
  // searches there, and the summary gives D = (K_d - K_u) / K_u (eq. 3.7). False when
  // there are no results to keep.
  bool keepAsUndamaged();
  void forgetUndamaged();

 signals:
  void runEnded(bool completed);  // finished, failed or cancelled

 private:
  void reloadRecords();
  void reloadProblem();
  bool applyProblem(const IdentificationSpec& id, const QString& what);
  void onProblemCellChanged(int row, int column);
  void pollProgress();  // the 10 Hz timer: take what the worker posted, redraw
  void addResultRow(const IdentifiedRecord& r);
  void updateSummary();
  void showUndamaged();
  void endRun(bool completed, const QString& message);

  SessionDocument* doc_;
  BackgroundJob* job_;
  std::shared_ptr<IdentificationProgress> mailbox_;
  QTimer* timer_;
  QElapsedTimer clock_, sinceDraw_;
  bool pendingRedraw_ = false;
  QCheckBox *time_, *frequency_;
  QListWidget* records_;
  QTableWidget* unknowns_;
  QDoubleSpinBox *bandLow_, *bandHigh_, *quietBegin_, *quietEnd_;
  QCheckBox* pool_;
  std::map<std::string, std::pair<double, double>> lastBounds_;  // bounds of an unknown switched off
  bool loadingProblem_ = false;
  QComboBox* optimizer_;
  QSpinBox *runs_, *generations_, *seed_, *jobs_;
  QPushButton *run_, *cancel_, *keepUndamaged_, *forgetUndamaged_;
  QLabel* undamagedLabel_;
  std::map<std::string, ident::SubstructureParameters> undamaged_;
  QProgressBar* progress_;
  QLabel *eta_, *status_, *summary_;
  PlotWidget *fitness_, *parameters_, *overlay_;
  QTableWidget* table_;
  plot::IdentificationHistory history_;
  std::vector<IdentifiedRecord> results_;
  QStringList warnings_;
  long generationsReceived_ = 0;
};

}  // namespace spud::gui
