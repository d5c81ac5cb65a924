#pragma once
// Campaign page: runs the whole chain on the saved session (`spudlab-cli campaign`, the
// same command CI and the README run) in a child process, shows each step's state as it
// goes, and the HTML report when it is done. Cancel stops the child within a second; the
// identification's finished records are checkpointed in the report folder, so running
// again resumes after them. A child process rather than a thread: a crash or a runaway
// step can never take the technician's window (and unsaved edits) with it.
#include <QProcess>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTextBrowser;

namespace spud::gui {

class SessionDocument;

class CampaignPage : public QWidget {
  Q_OBJECT
 public:
  explicit CampaignPage(SessionDocument* doc, QWidget* parent = nullptr);
  ~CampaignPage() override;  // stops a running campaign (kill, wait up to a second)

  // Where spudlab-cli is: $SPUDLAB_CLI, else beside this executable, else ../cli/ (the
  // build tree). setCliPath overrides (tests).
  static QString defaultCliPath();
  void setCliPath(const QString& path) { cli_ = path; }
  void setReportFolder(const QString& folder);
  void setQuickRun(bool on);

  // Starts the campaign; false (and the reason on the status line) when it cannot start.
  bool start();
  void cancel();
  bool running() const { return process_ && process_->state() != QProcess::NotRunning; }
  QString statusText() const;
  QListWidget* steps() const { return steps_; }
  QTextBrowser* report() const { return report_; }

 signals:
  void finished(bool ok);

 private:
  void onOutput();
  void onFinished(int exitCode, QProcess::ExitStatus status);
  void markStep(const QString& name, const QString& state);
  void sessionChanged();

  SessionDocument* doc_;
  QString cli_;
  QLineEdit* reportDir_;
  QSpinBox* jobs_;
  QComboBox* optimizer_;
  QCheckBox* quick_;
  QPushButton* run_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QListWidget* steps_;
  QLabel* status_;
  QLabel* verdict_;
  QPlainTextEdit* log_;
  QTextBrowser* report_;
  QProcess* process_ = nullptr;
  QByteArray pending_;
  bool cancelled_ = false;
};

}  // namespace spud::gui
