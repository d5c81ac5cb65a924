#pragma once
// Model calibration on the calibration page: "Calibrate model (dry run)" runs what
// `spudlab-cli calibrate model SESSION --dry-run` runs (the session's leg-sway estimate
// and impact frequencies, calibration/model/session_calibration.h, the CLI's default
// options) on the document's rig, in a background job, and shows the predictions before
// and after against the measurements and the fitted parameters with their standard
// errors. Nothing is written; "Apply to rig" makes the calibrated rig an undoable edit.
#include <QString>
#include <QWidget>
#include <memory>

#include "calibration/model/model_calibration.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace spud::gui {

class BackgroundJob;
class SessionDocument;

class ModelCalibrationPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ModelCalibrationPanel(SessionDocument* doc, QWidget* parent = nullptr);

  // Starts the dry run; false (and the reason on the status line) when it cannot start.
  bool calibrate();
  // The calibrated rig as the undoable edit "Calibrate model"; false without a result.
  bool applyToRig();

  const cal::ModelCalibration* result() const { return result_.get(); }
  BackgroundJob* job() const { return job_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* applyButton() const { return apply_; }
  QTableWidget* residualTable() const { return residuals_; }
  QTableWidget* parameterTable() const { return parameters_; }
  QString statusText() const;

  // The document's session was replaced / its rig edited: earlier results no longer apply.
  void sessionReplaced();
  void rigChanged();

 signals:
  void calibrated(bool ok);

 private:
  struct Result;
  void showResult(const Result& r);
  void clearResults(const QString& status);

  SessionDocument* doc_;
  BackgroundJob* job_;
  QPushButton* run_;
  QPushButton* apply_;
  QLabel* status_;
  QTableWidget* residuals_;
  QTableWidget* parameters_;
  QLabel* notes_;
  std::shared_ptr<cal::ModelCalibration> result_;
  std::shared_ptr<Result> pending_;
  int generation_ = 0;  // bumped when the rig or session changes: a running result is stale
  int pendingGeneration_ = -1;
  bool applying_ = false;
};

}  // namespace spud::gui
