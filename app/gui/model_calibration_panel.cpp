#include "app/gui/model_calibration_panel.h"

#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "app/gui/background_job.h"
#include "app/gui/session_document.h"
#include "app/gui/status_text.h"
#include "calibration/model/session_calibration.h"
#include "core/util/error.h"

namespace spud::gui {

struct ModelCalibrationPanel::Result {
  cal::SessionMeasurements measurements;
  cal::ModelCalibration calibration;
};

namespace {

bool hasMeasurements(const Session& s) { return s.staticTests.legsFile || !s.impactTests.empty(); }

QTableWidgetItem* numberItem(double v, int digits = 7) {
  auto* item = new QTableWidgetItem(std::isfinite(v) ? QString::number(v, 'g', digits) : QStringLiteral("–"));
  item->setData(Qt::UserRole, v);
  return item;
}

QTableWidget* makeTable(const QString& name, const QStringList& headers, const QStringList& tips) {
  auto* t = new QTableWidget(0, static_cast<int>(headers.size()));
  t->setObjectName(name);
  t->setHorizontalHeaderLabels(headers);
  for (int c = 0; c < tips.size() && c < headers.size(); ++c) t->horizontalHeaderItem(c)->setToolTip(tips[c]);
  t->horizontalHeader()->setStretchLastSection(true);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->verticalHeader()->hide();
  return t;
}

}  // namespace

ModelCalibrationPanel::ModelCalibrationPanel(SessionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  job_ = new BackgroundJob(this);
  run_ = new QPushButton(tr("Calibrate model (dry run)"));
  run_->setObjectName("calibrateModel");
  run_->setToolTip(tr("What spudlab-cli calibrate model SESSION --dry-run computes (joint_kr fitted to the leg-sway "
                      "estimate and the impact frequencies), starting from the rig as edited here; nothing is written"));
  apply_ = new QPushButton(tr("Apply to rig"));
  apply_->setObjectName("applyCalibration");
  apply_->setToolTip(tr("Replace the rig by the calibrated one (undoable; saved with the session)"));
  apply_->setEnabled(false);
  status_ = new QLabel;
  status_->setObjectName("modelCalibrationStatus");
  status_->setWordWrap(true);
  residuals_ = makeTable("calibrationResiduals",
                         {tr("quantity"), tr("SI unit"), tr("measured"), tr("uncertainty u"), tr("model before"), tr("model after"),
                          tr("before: (model − measured)/u (–)"), tr("after (–)"), tr("measured in")},
                         {QString(), tr("Unit of the row's values (N/m or Hz)"), tr("In the row's unit"),
                          tr("Standard uncertainty, the row's unit: the weight of the residual"),
                          tr("Prediction of the rig before the calibration, the row's unit"),
                          tr("Prediction of the calibrated rig, the row's unit"), tr("Normalised residual before"),
                          tr("Normalised residual after")});
  parameters_ = makeTable("calibrationParameters",
                          {tr("parameter"), tr("SI unit"), tr("start"), tr("calibrated"), tr("standard error"), tr("95% low"), tr("95% high")},
                          {QString(), tr("Unit of the row's values"), tr("Value in the rig before, the row's unit"),
                           tr("Fitted value, the row's unit"), tr("One standard error (delta method), the row's unit"),
                           tr("exp(ln p − 1.96 SE(ln p)), the row's unit"), tr("exp(ln p + 1.96 SE(ln p)), the row's unit")});
  notes_ = new QLabel;
  notes_->setWordWrap(true);
  notes_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(apply_);
  buttons->addStretch();
  auto* resBox = new QGroupBox(tr("Predicted against measured, before and after"));
  (new QVBoxLayout(resBox))->addWidget(residuals_);
  auto* parBox = new QGroupBox(tr("Fitted parameters"));
  (new QVBoxLayout(parBox))->addWidget(parameters_);
  auto* split = new QSplitter(Qt::Vertical);
  split->addWidget(resBox);
  split->addWidget(parBox);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buttons);
  layout->addWidget(status_);
  layout->addWidget(split, 1);
  layout->addWidget(notes_);

  connect(run_, &QPushButton::clicked, this, [this] { calibrate(); });
  connect(apply_, &QPushButton::clicked, this, [this] { applyToRig(); });
  connect(job_, &BackgroundJob::progress, this, [this](double, const QString& t) { status_->setText(t); });
  connect(job_, &BackgroundJob::finished, this, [this] {
    run_->setEnabled(true);
    if (pendingGeneration_ != generation_) {
      clearResults(tr("The session or its rig changed while calibrating: run the calibration again."));
      emit calibrated(false);
      return;
    }
    showResult(*pending_);
    emit calibrated(true);
  });
  connect(job_, &BackgroundJob::failed, this, [this](const QString& m) {
    run_->setEnabled(true);
    clearResults(QString());
    status_->setText(errorHtml(m));
    emit calibrated(false);
  });
  sessionReplaced();
}

QString ModelCalibrationPanel::statusText() const { return status_->text(); }

bool ModelCalibrationPanel::calibrate() {
  if (job_->running()) return false;
  const Session s = doc_->session();
  if (!hasMeasurements(s)) {
    status_->setText(tr("This session has neither a leg-sway table (static_tests.legs) nor impact tests (impact_tests): "
                        "there is nothing to calibrate the model against."));
    return false;
  }
  pending_ = std::make_shared<Result>();
  pendingGeneration_ = generation_;
  auto out = pending_;
  run_->setEnabled(false);
  apply_->setEnabled(false);
  status_->setText(tr("Calibrating…"));
  job_->start(tr("Model calibration"), [s, out](JobContext& ctx) {
    ctx.report(0.0, QObject::tr("Reading the leg-sway table and the impact records…"));
    out->measurements = cal::measurementsFromSession(s);
    if (out->measurements.measurements.count() == 0)
      throw InputError(s.folder.string(), "no measurement: the session has no static_tests.legs or impact_tests");
    ctx.report(0.3, QObject::tr("Fitting the rig parameters…"));
    out->calibration = cal::calibrateModel(s.rig, out->measurements.measurements, cal::sessionCalibrationDefaults(s));
  });
  return true;
}

bool ModelCalibrationPanel::applyToRig() {
  if (!result_ || job_->running()) return false;
  applying_ = true;
  doc_->setRig(result_->calibratedRig, tr("Calibrate model"));
  applying_ = false;
  apply_->setEnabled(false);
  status_->setText(tr("The calibrated rig is applied (Undo takes it back). Save the session to keep it."));
  return true;
}

void ModelCalibrationPanel::showResult(const Result& r) {
  const cal::ModelCalibration& c = r.calibration;
  result_ = std::make_shared<cal::ModelCalibration>(c);
  residuals_->setRowCount(static_cast<int>(c.residuals.size()));
  for (int i = 0; i < residuals_->rowCount(); ++i) {
    const cal::ResidualRow& row = c.residuals[static_cast<std::size_t>(i)];
    residuals_->setItem(i, 0, new QTableWidgetItem(QString::fromStdString(row.quantity)));
    residuals_->setItem(i, 1, new QTableWidgetItem(QString::fromStdString(row.unit)));
    residuals_->setItem(i, 2, numberItem(row.measured));
    residuals_->setItem(i, 3, numberItem(row.uncertainty, 4));
    residuals_->setItem(i, 4, numberItem(row.before));
    residuals_->setItem(i, 5, numberItem(row.after));
    residuals_->setItem(i, 6, numberItem(row.normalizedBefore(), 4));
    residuals_->setItem(i, 7, numberItem(row.normalizedAfter(), 4));
    residuals_->setItem(i, 8, new QTableWidgetItem(QString::fromStdString(row.source)));
  }
  residuals_->resizeColumnsToContents();
  parameters_->setRowCount(static_cast<int>(c.parameters.size()));
  for (int i = 0; i < parameters_->rowCount(); ++i) {
    const cal::ParameterEstimate& p = c.parameters[static_cast<std::size_t>(i)];
    parameters_->setItem(i, 0, new QTableWidgetItem(QString::fromStdString(p.name)));
    parameters_->setItem(i, 1, new QTableWidgetItem(QString::fromStdString(p.unit)));
    parameters_->setItem(i, 2, numberItem(p.initial));
    parameters_->setItem(i, 3, numberItem(p.value));
    parameters_->setItem(i, 4, numberItem(p.stdError, 4));
    parameters_->setItem(i, 5, numberItem(p.lower95));
    parameters_->setItem(i, 6, numberItem(p.upper95));
  }
  parameters_->resizeColumnsToContents();
  QStringList notes;
  QString fit = tr("χ² %1 → %2 on %3 degrees of freedom").arg(c.chi2Before, 0, 'g', 4).arg(c.chi2After, 0, 'g', 4).arg(c.dof);
  if (c.pValue >= 0) fit += tr(" (p = %1)").arg(c.pValue, 0, 'g', 3);
  fit += tr("; condition number %1; %2 iterations.").arg(c.after.conditionNumber, 0, 'g', 3).arg(c.iterations);
  notes << fit;
  for (const std::string& n : r.measurements.notes) notes << QString::fromStdString(n);
  for (const std::string& w : r.measurements.warnings) notes << tr("warning: %1").arg(QString::fromStdString(w));
  for (const std::string& w : c.warnings) notes << tr("warning: %1").arg(QString::fromStdString(w));
  notes_->setText(notes.join(QLatin1Char('\n')));
  apply_->setEnabled(true);
  status_->setText(tr("Dry run done: nothing was written. “Apply to rig” makes the calibrated rig an undoable edit."));
}

void ModelCalibrationPanel::clearResults(const QString& status) {
  result_.reset();
  residuals_->setRowCount(0);
  parameters_->setRowCount(0);
  notes_->clear();
  apply_->setEnabled(false);
  status_->setText(status);
}

void ModelCalibrationPanel::sessionReplaced() {
  ++generation_;
  const Session& s = doc_->session();
  run_->setEnabled(!job_->running() && hasMeasurements(s));
  clearResults(hasMeasurements(s)
                   ? tr("Calibrates joint_kr against the session's leg-sway estimate and impact frequencies, as "
                        "spudlab-cli calibrate model --dry-run.")
                   : tr("This session has neither a leg-sway table (static_tests.legs) nor impact tests (impact_tests): "
                        "there is nothing to calibrate the model against."));
}

void ModelCalibrationPanel::rigChanged() {
  if (applying_) return;  // our own edit: the results shown are what was applied
  ++generation_;
  if (result_) clearResults(tr("The rig changed since the calibration: run it again."));
}

}  // namespace spud::gui
