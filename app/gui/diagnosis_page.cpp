#include "app/gui/diagnosis_page.h"

#include <QElapsedTimer>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QThread>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "app/gui/background_job.h"
#include "app/gui/diagnosis_tables.h"
#include "app/gui/plot_widget.h"
#include "app/gui/status_text.h"
#include "app/gui/session_document.h"
#include "app/plot/bar_chart.h"
#include "app/report/campaign_figures.h"
#include "calibration/diagnosis/diagnosis_json.h"
#include "calibration/diagnosis/effect_library.h"

namespace spud::gui {

namespace {

QString mapPlaceholder(const Session& s) {
  return s.dynamicTests.empty()
             ? QObject::tr("This session has no shaker records (dynamic_tests in session.json): the diagnosis checks the "
                           "static and impact stages only, and there is no gap map.")
             : QObject::tr("Run the diagnosis to see where the model and the shaker records disagree (channel × band).");
}

}  // namespace

DiagnosisPage::DiagnosisPage(SessionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  job_ = new BackgroundJob(this);
  effects_ = new QListWidget;
  effects_->setObjectName("diagnosisEffects");
  effects_->setToolTip(tr("Candidate unmodelled effects to try (--effects); all checked is --effects all"));
  for (const std::string& name : diag::effectNames()) {
    auto* item = new QListWidgetItem(QString::fromStdString(name), effects_);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Checked);
  }
  effects_->setMaximumHeight(200);
  folds_ = new QSpinBox;
  folds_->setObjectName("diagnosisFolds");
  folds_->setRange(2, 20);
  folds_->setValue(5);
  folds_->setToolTip(tr("k-fold split of the shaker records: each fold is held out once (--folds)"));
  jobs_ = new QSpinBox;
  jobs_->setObjectName("diagnosisJobs");
  jobs_->setRange(1, std::max(1, QThread::idealThreadCount()));
  jobs_->setValue(jobs_->maximum());
  jobs_->setToolTip(tr("Candidates evaluated in parallel (--jobs); the results do not depend on it"));
  run_ = new QPushButton(tr("Diagnose"));
  run_->setObjectName("runDiagnosis");
  run_->setToolTip(tr("What spudlab-cli diagnose SESSION computes, on the rig as edited here"));
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setObjectName("cancelDiagnosis");
  cancel_->setEnabled(false);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  status_ = new QLabel;
  status_->setObjectName("diagnosisStatus");
  status_->setWordWrap(true);
  verdict_ = new QLabel;
  verdict_->setObjectName("diagnosisVerdict");
  verdict_->setWordWrap(true);
  verdict_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  QFont big = verdict_->font();
  big.setPointSizeF(big.pointSizeF() * 1.5);
  big.setBold(true);
  verdict_->setFont(big);
  location_ = new QLabel;
  location_->setWordWrap(true);
  map_ = new PlotWidget;
  map_->setObjectName("diagnosisGapMap");
  beforeAfter_ = new PlotWidget;
  beforeAfter_->setObjectName("diagnosisBeforeAfter");
  beforeAfter_->setPlaceholder(tr("Select a candidate: its held-out gap per stage before and after."));
  stages_ = new QTableWidget(0, 0);
  stages_->setObjectName("diagnosisStages");
  setupStageTable(stages_);
  candidates_ = new QTableWidget(0, 0);
  candidates_->setObjectName("diagnosisCandidates");
  setupCandidateTable(candidates_);
  connect(candidates_, &QTableWidget::currentCellChanged, this, [this](int row, int, int, int) { showCandidate(row); });
  notes_ = new QLabel;
  notes_->setWordWrap(true);

  auto* options = new QGroupBox(tr("Options"));
  auto* optL = new QVBoxLayout(options);
  optL->addWidget(new QLabel(tr("Effects to try:")));
  optL->addWidget(effects_);
  auto* form = new QFormLayout;
  form->addRow(tr("Folds"), folds_);
  form->addRow(tr("Threads"), jobs_);
  optL->addLayout(form);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  optL->addLayout(buttons);
  optL->addWidget(progress_);
  optL->addStretch();
  options->setMaximumWidth(320);

  auto* stageBox = new QGroupBox(tr("Stages: gap and noise floor"));
  (new QVBoxLayout(stageBox))->addWidget(stages_);
  auto* candBox = new QGroupBox(tr("Candidate effects, best first"));
  (new QVBoxLayout(candBox))->addWidget(candidates_);
  auto* results = new QSplitter(Qt::Vertical);
  results->addWidget(stageBox);
  auto* pictures = new QSplitter(Qt::Horizontal);
  pictures->addWidget(map_);
  pictures->addWidget(beforeAfter_);
  pictures->setStretchFactor(0, 3);
  pictures->setStretchFactor(1, 2);
  results->addWidget(pictures);
  results->addWidget(candBox);
  results->setStretchFactor(0, 1);
  results->setStretchFactor(1, 3);
  results->setStretchFactor(2, 2);
  auto* right = new QVBoxLayout;
  right->addWidget(status_);
  right->addWidget(verdict_);
  right->addWidget(location_);
  right->addWidget(results, 1);
  right->addWidget(notes_);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(options);
  layout->addLayout(right, 1);

  connect(run_, &QPushButton::clicked, this, [this] { start(); });
  connect(cancel_, &QPushButton::clicked, this, &DiagnosisPage::cancel);
  connect(job_, &BackgroundJob::progress, this, [this](double f, const QString& what) {
    progress_->setValue(static_cast<int>(f * 1000));
    status_->setText(tr("Diagnosing: %1").arg(what));
  });
  connect(job_, &BackgroundJob::finished, this, [this] {
    setRunning(false);
    if (std::exchange(discard_, false)) return;
    showResult(*pending_);
    emit finished(true);
  });
  connect(job_, &BackgroundJob::failed, this, [this](const QString& m) {
    setRunning(false);
    if (std::exchange(discard_, false)) return;
    status_->setText(cancelFlag_ && cancelFlag_->load() ? tr("Cancelled: no result.") : errorHtml(m));
    emit finished(false);
  });
  connect(doc_, &SessionDocument::sessionReplaced, this, &DiagnosisPage::sessionReplaced);
  connect(doc_, &SessionDocument::rigChanged, this, &DiagnosisPage::rigChanged);
  sessionReplaced();
}

DiagnosisPage::~DiagnosisPage() {
  // The job's own destructor waits for its thread: the core must be told to stop first.
  if (cancelFlag_) cancelFlag_->store(true);
}

void DiagnosisPage::setEffects(const QStringList& names) {
  for (int i = 0; i < effects_->count(); ++i)
    effects_->item(i)->setCheckState(names.contains(effects_->item(i)->text()) ? Qt::Checked : Qt::Unchecked);
}

QStringList DiagnosisPage::checkedEffects() const {
  QStringList names;
  for (int i = 0; i < effects_->count(); ++i)
    if (effects_->item(i)->checkState() == Qt::Checked) names << effects_->item(i)->text();
  return names;
}

void DiagnosisPage::setFolds(int folds) { folds_->setValue(folds); }
void DiagnosisPage::setJobs(int jobs) { jobs_->setValue(jobs); }
bool DiagnosisPage::running() const { return job_->running(); }
QString DiagnosisPage::statusText() const { return status_->text(); }

bool DiagnosisPage::start() {
  if (running()) return false;
  const QStringList effects = checkedEffects();
  if (effects.isEmpty()) {
    status_->setText(tr("Check at least one effect to try."));
    return false;
  }
  diag::DiagnosisOptions o;
  o.effects = effects.size() == effects_->count() ? std::string("all") : effects.join(QLatin1Char(',')).toStdString();
  o.folds = folds_->value();
  o.jobs = jobs_->value();
  const Session s = doc_->session();
  clearResults();
  cancelFlag_ = std::make_shared<std::atomic<bool>>(false);
  pending_ = std::make_shared<Result>();
  discard_ = false;
  auto out = pending_;
  auto flag = cancelFlag_;
  setRunning(true);
  status_->setText(tr("Diagnosing…"));
  job_->start(tr("Diagnosis"), [s, o, out, flag](JobContext& ctx) {
    diag::DiagnosisOptions options = o;
    options.cancel = flag.get();
    // The core calls this one step at a time, from whichever of its threads finished one.
    options.progress = [&ctx](double fraction, const std::string& what) { ctx.report(fraction, QString::fromStdString(what)); };
    try {
      out->report = diag::diagnose(s, options);
    } catch (const diag::DiagnosisCancelled&) {
      return;  // the job's own flag is set too: it reports "Cancelled."
    }
    out->json = diag::diagnosisJson(out->report);
  });
  return true;
}

void DiagnosisPage::cancel() {
  if (!running()) return;
  if (cancelFlag_) cancelFlag_->store(true);
  job_->cancel();
  status_->setText(tr("Cancelling…"));
}

void DiagnosisPage::setRunning(bool on) {
  run_->setEnabled(!on);
  cancel_->setEnabled(on);
  effects_->setEnabled(!on);
  folds_->setEnabled(!on);
  jobs_->setEnabled(!on);
  if (on) progress_->setValue(0);
}

void DiagnosisPage::showResult(const Result& r) {
  report_ = std::make_shared<diag::DiagnosisReport>(r.report);
  json_ = std::make_shared<nlohmann::ordered_json>(r.json);
  progress_->setValue(progress_->maximum());
  verdict_->setText(QString::fromStdString(r.report.verdict.sentence));
  QString located;
  if (!r.report.location.region.empty()) located = tr("Located: %1").arg(QString::fromStdString(r.report.location.region));
  if (!r.report.location.explainedAt.empty())
    located += (located.isEmpty() ? QString() : QStringLiteral("\n")) + tr("Explained at: %1").arg(QString::fromStdString(r.report.location.explainedAt));
  location_->setText(located);
  plot::FigurePtr map = report::makeDiagnosisGapMapFigure(r.json);
  map_->setFigure(map);
  if (!map) map_->setPlaceholder(mapPlaceholder(doc_->session()));
  fillStageTable(stages_, r.report);
  fillCandidateTable(candidates_, r.report);
  if (!r.report.candidates.empty()) showCandidate(0);
  QStringList notes;
  for (const std::string& n : r.report.notes) notes << QString::fromStdString(n);
  for (const std::string& w : r.report.allWarnings()) notes << tr("Warning: ") + QString::fromStdString(w);
  notes_->setText(notes.join(QLatin1Char('\n')));
  status_->setText(tr("Diagnosed: %1 candidate effect(s) and %2 pair(s), %3 not testable, %4 folds. The verdict:")
                       .arg(r.report.candidates.size())
                       .arg(r.report.pairs.size())
                       .arg(r.report.notTested.size())
                       .arg(folds_->value()));
}

void DiagnosisPage::clearResults() {
  report_.reset();
  json_.reset();
  verdict_->clear();
  location_->clear();
  notes_->clear();
  stages_->setRowCount(0);
  candidates_->setRowCount(0);
  map_->setFigure(nullptr);
  map_->setPlaceholder(mapPlaceholder(doc_->session()));
  beforeAfter_->setFigure(nullptr);
}

// The held-out gap of each stage (z: standard deviations above its noise floor) with the
// session's model and with the candidate added: where the effect closes the gap and where
// it does not. z <= 0.1 (at the floor) is drawn at 0.1 on the log axis.
void DiagnosisPage::showCandidate(int row) {
  const diag::CandidateResult* hypothesis = report_ ? hypothesisAtRow(*report_, row) : nullptr;
  if (!hypothesis) return;
  const diag::CandidateResult& c = *hypothesis;
  auto chart = std::make_shared<plot::BarChart>();
  chart->title = tr("Held-out gap per stage: before and after %1").arg(QString::fromStdString(c.name()));
  chart->xLabel = tr("stage");
  chart->y = {tr("gap z (σ above the noise floor)"), true, 0.1, {}};
  plot::BarGroup before{tr("session's model"), {}, {}}, after{tr("with %1").arg(QString::fromStdString(c.name())), {}, {}};
  for (const auto& [stage, z] : c.stageZBefore) {
    chart->categories.push_back(QString::fromStdString(stage));
    before.values.push_back(std::max(z, 0.1));
    const auto a = c.stageZAfter.find(stage);
    after.values.push_back(a == c.stageZAfter.end() ? std::nan("") : std::max(a->second, 0.1));
  }
  chart->groups = {before, after};
  beforeAfter_->setFigure(chart);
}

void DiagnosisPage::sessionReplaced() {
  if (running()) {  // the result would be of the previous session
    discard_ = true;
    cancel();
  }
  clearResults();
  progress_->setValue(0);
  const Session& s = doc_->session();
  status_->setText(s.identification ? tr("Diagnoses the session as spudlab-cli diagnose does; choose the effects and press Diagnose.")
                                    : tr("This session has no identification block (substructure and unknowns): the "
                                         "diagnosis cannot run on it."));
}

void DiagnosisPage::rigChanged() {
  if (running() || report_)
    status_->setText(tr("The rig changed since this diagnosis started: run it again for the rig as it is now."));
}

}  // namespace spud::gui
