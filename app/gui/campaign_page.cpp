#include "app/gui/campaign_page.h"

#include <QCheckBox>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTextBrowser>
#include <QThread>
#include <QTimer>
#include <QUrl>
#include <QVBoxLayout>

#include "app/gui/optimizer_choice.h"
#include "app/gui/session_document.h"

namespace spud::gui {
namespace {

// The campaign's steps in order, as `spudlab-cli campaign` names them on stderr.
const char* const kSteps[] = {"springs", "legs", "impact", "model_calibration", "identification_time",
                              "identification_frequency", "diagnosis", "figures"};

}  // namespace

QString CampaignPage::defaultCliPath() {
  const QString env = qEnvironmentVariable("SPUDLAB_CLI");
  if (!env.isEmpty()) return env;
  const QDir here(QCoreApplication::applicationDirPath());
  for (const QString& c : {here.filePath("spudlab-cli"), here.filePath("../cli/spudlab-cli")})
    if (QFileInfo(c).isExecutable()) return QFileInfo(c).canonicalFilePath();
  return "spudlab-cli";  // on PATH
}

CampaignPage::CampaignPage(SessionDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc), cli_(defaultCliPath()) {
  reportDir_ = new QLineEdit;
  reportDir_->setObjectName("reportFolder");
  reportDir_->setToolTip(tr("Folder for report.html, campaign.json and the figures (new, empty or an earlier report)"));
  jobs_ = new QSpinBox;
  jobs_->setRange(1, std::max(1, QThread::idealThreadCount()));
  jobs_->setValue(jobs_->maximum());
  jobs_->setToolTip(tr("Threads for the identification and the diagnosis (at most the cores)"));
  optimizer_ = makeOptimizerChoice("campaignOptimizer");
  quick_ = new QCheckBox(tr("Quick check (two records, short search, two candidate effects)"));
  quick_->setToolTip(tr("A few seconds' run of every step, to check the session before the full campaign"));
  run_ = new QPushButton(tr("Run campaign"));
  run_->setObjectName("runCampaign");
  cancel_ = new QPushButton(tr("Cancel"));
  cancel_->setEnabled(false);
  progress_ = new QProgressBar;
  progress_->setRange(0, static_cast<int>(std::size(kSteps)));
  steps_ = new QListWidget;
  steps_->setObjectName("campaignSteps");
  steps_->setMaximumWidth(260);
  for (const char* s : kSteps) steps_->addItem(QString("%1: -").arg(s));
  status_ = new QLabel(tr("Runs the whole chain on the saved session."));
  status_->setWordWrap(true);
  verdict_ = new QLabel;
  verdict_->setWordWrap(true);
  verdict_->setStyleSheet("font-weight: bold");
  log_ = new QPlainTextEdit;
  log_->setReadOnly(true);
  log_->setMaximumBlockCount(2000);
  log_->setMaximumHeight(120);
  report_ = new QTextBrowser;
  report_->setObjectName("campaignReport");
  report_->setOpenExternalLinks(false);

  auto* form = new QFormLayout;
  form->addRow(tr("Report folder"), reportDir_);
  form->addRow(tr("Threads"), jobs_);
  form->addRow(tr("Optimizer"), optimizer_);
  form->addRow(QString(), quick_);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_);
  buttons->addWidget(cancel_);
  buttons->addWidget(progress_, 1);
  auto* left = new QVBoxLayout;
  left->addWidget(steps_);
  auto* body = new QHBoxLayout;
  body->addLayout(left);
  body->addWidget(report_, 1);
  auto* v = new QVBoxLayout(this);
  v->addLayout(form);
  v->addLayout(buttons);
  v->addWidget(status_);
  v->addWidget(verdict_);
  v->addLayout(body, 1);
  v->addWidget(log_);

  connect(run_, &QPushButton::clicked, this, [this] { start(); });
  connect(cancel_, &QPushButton::clicked, this, &CampaignPage::cancel);
  connect(doc_, &SessionDocument::sessionReplaced, this, &CampaignPage::sessionChanged);
  connect(doc_, &SessionDocument::saved, this, &CampaignPage::sessionChanged);
  sessionChanged();
}

CampaignPage::~CampaignPage() {
  if (!running()) return;
  process_->disconnect(this);
  process_->kill();
  process_->waitForFinished(1000);
}

void CampaignPage::sessionChanged() {
  const QString f = doc_->folder();
  if (!f.isEmpty() && !running()) reportDir_->setText(QDir::cleanPath(f) + "-report");
}

void CampaignPage::setReportFolder(const QString& folder) { reportDir_->setText(folder); }
void CampaignPage::setQuickRun(bool on) { quick_->setChecked(on); }
QString CampaignPage::statusText() const { return status_->text(); }

void CampaignPage::markStep(const QString& name, const QString& state) {
  for (int i = 0; i < steps_->count(); ++i)
    if (steps_->item(i)->text().startsWith(name + ":")) steps_->item(i)->setText(name + ": " + state);
}

bool CampaignPage::start() {
  if (running()) return false;
  if (doc_->folder().isEmpty() || doc_->isModified()) {
    status_->setText(tr("Save the session first: the campaign runs on the session as it is on disk."));
    return false;
  }
  if (reportDir_->text().trimmed().isEmpty()) {
    status_->setText(tr("Give a report folder."));
    return false;
  }
  QStringList args{"campaign", doc_->folder(), "--report", reportDir_->text().trimmed(), "--jobs", QString::number(jobs_->value()),
                   "--optimizer", optimizer_->currentData().toString()};
  if (quick_->isChecked())
    args << "--records" << "F1,F2" << "--generations" << "5" << "--runs" << "2" << "--effects" << "leg_hull_joint,leg_support_joint"
         << "--folds" << "2";
  for (int i = 0; i < steps_->count(); ++i) steps_->item(i)->setText(QString("%1: -").arg(kSteps[i]));
  progress_->setValue(0);
  log_->clear();
  verdict_->clear();
  report_->clear();
  pending_.clear();
  cancelled_ = false;
  delete process_;
  process_ = new QProcess(this);
  process_->setProgram(cli_);
  process_->setArguments(args);
  connect(process_, &QProcess::readyReadStandardError, this, &CampaignPage::onOutput);
  connect(process_, &QProcess::finished, this, &CampaignPage::onFinished);
  connect(process_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError e) {
    if (e == QProcess::FailedToStart) {
      status_->setText(tr("Could not start %1: %2").arg(cli_, process_->errorString()));
      run_->setEnabled(true);
      cancel_->setEnabled(false);
      emit finished(false);
    }
  });
  process_->start();
  run_->setEnabled(false);
  cancel_->setEnabled(true);
  status_->setText(tr("Running: %1").arg(args.join(' ')));
  return true;
}

void CampaignPage::cancel() {
  if (!running()) return;
  cancelled_ = true;
  process_->terminate();
  // A step deep in a computation does not look at SIGTERM: kill after half a second.
  QTimer::singleShot(500, process_, [p = process_] {
    if (p->state() != QProcess::NotRunning) p->kill();
  });
}

void CampaignPage::onOutput() {
  pending_ += process_->readAllStandardError();
  int nl;
  while ((nl = pending_.indexOf('\n')) >= 0) {
    const QString line = QString::fromUtf8(pending_.left(nl));
    pending_.remove(0, nl + 1);
    log_->appendPlainText(line);
    // "campaign: <step> ..." starts a step; the ones before it are done.
    if (line.startsWith("campaign: ") && line.endsWith(" ...")) {
      const QString name = line.mid(10, line.size() - 14);
      for (int i = 0; i < steps_->count(); ++i) {
        if (kSteps[i] == name) {
          markStep(name, tr("running"));
          progress_->setValue(i);
        }
      }
    }
  }
}

void CampaignPage::onFinished(int exitCode, QProcess::ExitStatus status) {
  onOutput();
  run_->setEnabled(true);
  cancel_->setEnabled(false);
  if (cancelled_) {
    status_->setText(tr("Cancelled. Finished identification records are kept in the report folder's checkpoints: "
                        "running again resumes after them."));
    emit finished(false);
    return;
  }
  const QString dir = reportDir_->text().trimmed();
  QFile f(QDir(dir).filePath("campaign.json"));
  if (status != QProcess::NormalExit || !f.open(QIODevice::ReadOnly)) {
    status_->setText(tr("The campaign stopped without a report (exit code %1); see the log below.").arg(exitCode));
    emit finished(false);
    return;
  }
  const QJsonObject doc = QJsonDocument::fromJson(f.readAll()).object();
  for (const QJsonValue& s : doc["steps"].toArray()) {
    const QJsonObject o = s.toObject();
    markStep(o["name"].toString(), o["status"].toString());
  }
  markStep("figures", tr("ok"));
  progress_->setValue(progress_->maximum());
  verdict_->setText(doc["summary"].toObject()["sentence"].toString());
  report_->setSource(QUrl::fromLocalFile(QDir(dir).absoluteFilePath("report.html")));
  const bool ok = exitCode == 0;
  status_->setText(ok ? tr("Done: %1").arg(QDir(dir).absoluteFilePath("report.html"))
                      : tr("Done, but a step failed (marked in the list); the report says why."));
  emit finished(ok);
}

}  // namespace spud::gui
