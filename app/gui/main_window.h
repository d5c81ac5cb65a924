#pragma once
// The main window: a list of pages on the left (Session, Rig, Excitation, Import, Modes, Campaign)
// and the current page on the right, the File and Edit menus (New, Open, Save, Save As,
// recent sessions, Undo, Redo) and the status bar. The window only wires pages to the
// SessionDocument; each page is its own class and file.
#include <QMainWindow>
#include <vector>
#include <QStringList>

class QListWidget;
class QMenu;
class QStackedWidget;

namespace spud::gui {

class CampaignPage;
class ExcitationPage;
class ImportPage;
class ModesPage;
class CalibrationPage;
class DiagnosisPage;
class IdentificationPage;
class RigPage;
class SessionDocument;
class SessionPage;
class RecoveryStore;
struct RecoveryEntry;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a session folder or session.json; on failure shows the message (a dialog when
  // interactive, else only the status bar) and returns false.
  bool openSession(const QString& folderOrManifest);
  bool saveSessionAs(const QString& folder);
  // Dialog-free mode for tests and the screenshot tour.
  void setInteractive(bool on) { interactive_ = on; }
  QString lastError() const { return lastError_; }

  SessionDocument* document() const { return doc_; }
  QStringList pageNames() const;
  int pageCount() const;
  void showPage(int index);
  int currentPage() const;
  QWidget* page(int index) const;
  SessionPage* sessionPage() const { return sessionPage_; }
  RigPage* rigPage() const { return rigPage_; }
  ExcitationPage* excitationPage() const { return excitationPage_; }
  ImportPage* importPage() const { return importPage_; }
  CalibrationPage* calibrationPage() const { return calibrationPage_; }
  ModesPage* modesPage() const { return modesPage_; }
  IdentificationPage* identificationPage() const { return identificationPage_; }
  DiagnosisPage* diagnosisPage() const { return diagnosisPage_; }
  CampaignPage* campaignPage() const { return campaignPage_; }
  RecoveryStore* recovery() const { return recovery_; }

  // Autosaves left by SpudLab processes that ended abnormally; offerRecovery asks about
  // the newest (a dialog; without one, interactive off, it only lists them).
  std::vector<RecoveryEntry> recoverableSessions() const;
  void offerRecovery();
  bool restoreRecovery(const RecoveryEntry& e);

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void buildMenus();
  void rebuildRecentMenu();
  void updateTitle();
  void reportError(const QString& what, const QString& message);
  void askOpen();
  bool save();
  bool askSaveAs();

  SessionDocument* doc_;
  QListWidget* nav_;
  QStackedWidget* stack_;
  SessionPage* sessionPage_;
  RigPage* rigPage_;
  ExcitationPage* excitationPage_;
  ImportPage* importPage_;
  CalibrationPage* calibrationPage_;
  ModesPage* modesPage_;
  IdentificationPage* identificationPage_;
  DiagnosisPage* diagnosisPage_;
  CampaignPage* campaignPage_;
  RecoveryStore* recovery_;
  QMenu* recentMenu_ = nullptr;
  bool interactive_ = true;
  QString lastError_;
};

}  // namespace spud::gui
