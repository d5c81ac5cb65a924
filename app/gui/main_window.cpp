#include "app/gui/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QListWidget>
#include <QMenuBar>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSplitter>
#include <QStackedWidget>
#include <QStatusBar>
#include <QUndoStack>

#include "app/gui/calibration_page.h"
#include "app/gui/diagnosis_page.h"
#include "app/gui/excitation_page.h"
#include "app/gui/identification_page.h"
#include "app/gui/import_page.h"
#include "app/gui/campaign_page.h"
#include "app/gui/modes_page.h"
#include "app/gui/recent_sessions.h"
#include "app/gui/recovery_store.h"
#include "app/gui/rig_page.h"
#include "app/gui/session_document.h"
#include "app/gui/session_page.h"

namespace spud::gui {

// The document is a child object, so Qt deletes it in ~QWidget, after this destructor has
// run; its undo stack emits cleanChanged -> modifiedChanged while it dies, and the
// connected lambdas would call members of a MainWindow that is no longer one (UBSan's
// vptr check in the sanitizer build). Cut the document's connections to this window first.
MainWindow::~MainWindow() { doc_->disconnect(this); }

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  doc_ = new SessionDocument(this);
  doc_->newFromTemplate("lab-1to210");
  sessionPage_ = new SessionPage(doc_);
  rigPage_ = new RigPage(doc_);
  excitationPage_ = new ExcitationPage(doc_);
  importPage_ = new ImportPage(doc_);
  calibrationPage_ = new CalibrationPage(doc_);
  modesPage_ = new ModesPage(doc_);
  identificationPage_ = new IdentificationPage(doc_);
  diagnosisPage_ = new DiagnosisPage(doc_);
  campaignPage_ = new CampaignPage(doc_);

  nav_ = new QListWidget;
  nav_->setObjectName("pageList");
  nav_->setFixedWidth(130);
  stack_ = new QStackedWidget;
  const std::pair<QWidget*, QString> pages[] = {{sessionPage_, tr("Session")},
                                                {rigPage_, tr("Rig")},
                                                {excitationPage_, tr("Excitation")},
                                                {importPage_, tr("Import")},
                                                {calibrationPage_, tr("Calibration")},
                                                {modesPage_, tr("Modes")},
                                                {identificationPage_, tr("Identification")},
                                                {diagnosisPage_, tr("Diagnosis")},
                                                {campaignPage_, tr("Campaign")}};
  for (const auto& [w, name] : pages) {
    w->setObjectName(name.toLower() + "Page");
    stack_->addWidget(w);
    nav_->addItem(name);
  }
  auto* central = new QWidget;
  auto* row = new QHBoxLayout(central);
  row->setContentsMargins(4, 4, 4, 4);
  row->addWidget(nav_);
  row->addWidget(stack_, 1);
  setCentralWidget(central);
  connect(nav_, &QListWidget::currentRowChanged, stack_, &QStackedWidget::setCurrentIndex);
  nav_->setCurrentRow(0);

  connect(sessionPage_, &SessionPage::newRequested, this, [this](const QString& t) { doc_->newFromTemplate(t.toStdString()); });
  connect(sessionPage_, &SessionPage::openRequested, this, [this](const QString& f) {
    if (f.isEmpty()) askOpen();
    else openSession(f);
  });
  connect(sessionPage_, &SessionPage::saveRequested, this, &MainWindow::save);
  connect(sessionPage_, &SessionPage::saveAsRequested, this, &MainWindow::askSaveAs);
  connect(doc_, &SessionDocument::sessionReplaced, sessionPage_, &SessionPage::refresh);
  connect(doc_, &SessionDocument::rigChanged, sessionPage_, &SessionPage::refresh);
  connect(doc_, &SessionDocument::modifiedChanged, this, [this] {
    updateTitle();
    sessionPage_->refresh();
  });
  connect(doc_, &SessionDocument::sessionReplaced, this, &MainWindow::updateTitle);
  connect(doc_, &SessionDocument::saved, this, [this](const QString& f) {
    addRecentSession(f);
    rebuildRecentMenu();
    sessionPage_->refreshRecent();
    statusBar()->showMessage(tr("Saved %1").arg(f), 5000);
  });
  connect(importPage_, &ImportPage::importFailed, this, [this](const QString& m) { reportError(tr("Import"), m); });
  recovery_ = new RecoveryStore(doc_, this);
  connect(recovery_, &RecoveryStore::autosaveFailed, this, [this](const QString& m) {
    statusBar()->showMessage(tr("Autosave failed: %1").arg(m), 10000);
  });
  buildMenus();
  updateTitle();
  resize(1280, 800);
}

std::vector<RecoveryEntry> MainWindow::recoverableSessions() const { return RecoveryStore::orphaned(); }

bool MainWindow::restoreRecovery(const RecoveryEntry& e) {
  try {
    recovery_->restore(e);
  } catch (const std::exception& x) {
    reportError(tr("Restore autosave"), QString::fromStdString(x.what()));
    return false;
  }
  statusBar()->showMessage(tr("Restored the autosaved edits of %1; save to keep them").arg(e.sessionName), 10000);
  return true;
}

void MainWindow::offerRecovery() {
  const std::vector<RecoveryEntry> found = recoverableSessions();
  if (found.empty() || !interactive_) return;
  const RecoveryEntry& e = found.front();
  QMessageBox box(QMessageBox::Question, tr("Restore unsaved edits"),
                  tr("SpudLab did not close normally. Unsaved edits of the session \u201c%1\u201d%2 were autosaved at %3.\n\n"
                     "Restore them? (They stay unsaved until you save.)")
                      .arg(e.sessionName.isEmpty() ? tr("untitled") : e.sessionName,
                           e.sessionFolder.isEmpty() ? QString() : tr(" in %1").arg(e.sessionFolder),
                           QLocale().toString(e.savedAt.toLocalTime(), QLocale::ShortFormat)),
                  QMessageBox::NoButton, this);
  QPushButton* restore = box.addButton(tr("Restore"), QMessageBox::AcceptRole);
  QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
  box.addButton(tr("Not now"), QMessageBox::RejectRole);
  box.exec();
  if (box.clickedButton() == restore) restoreRecovery(e);
  else if (box.clickedButton() == discard) RecoveryStore::discard(e);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* n = file->addAction(tr("&New (1:210 lab rig)"), this, [this] { doc_->newFromTemplate("lab-1to210"); });
  n->setShortcut(QKeySequence::New);
  file->addAction(tr("&Open…"), QKeySequence::Open, this, &MainWindow::askOpen);
  file->addAction(tr("&Save"), QKeySequence::Save, this, &MainWindow::save);
  file->addAction(tr("Save &As…"), QKeySequence::SaveAs, this, &MainWindow::askSaveAs);
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  rebuildRecentMenu();
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (int i = 0; i < nav_->count(); ++i) {
    QAction* a = view->addAction(nav_->item(i)->text(), this, [this, i] { showPage(i); });
    a->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + i)));
  }
}

void MainWindow::rebuildRecentMenu() {
  if (!recentMenu_) return;
  recentMenu_->clear();
  for (const QString& f : recentSessions()) recentMenu_->addAction(f, this, [this, f] { openSession(f); });
  recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

void MainWindow::updateTitle() {
  const QString name = QString::fromStdString(doc_->session().name);
  setWindowTitle(QString("%1[*] - SpudLab").arg(name.isEmpty() ? tr("untitled") : name));
  setWindowModified(doc_->isModified());
}

void MainWindow::reportError(const QString& what, const QString& message) {
  lastError_ = message;
  statusBar()->showMessage(what + ": " + message, 10000);
  if (interactive_) QMessageBox::warning(this, what, message);
}

bool MainWindow::openSession(const QString& folderOrManifest) {
  try {
    doc_->open(folderOrManifest);
  } catch (const std::exception& e) {
    reportError(tr("Open session"), QString::fromStdString(e.what()));
    return false;
  }
  addRecentSession(doc_->folder());
  rebuildRecentMenu();
  sessionPage_->refreshRecent();
  statusBar()->showMessage(tr("Opened %1").arg(doc_->folder()), 5000);
  return true;
}

bool MainWindow::saveSessionAs(const QString& folder) {
  try {
    doc_->saveAs(folder);
    return true;
  } catch (const std::exception& e) {
    reportError(tr("Save session"), QString::fromStdString(e.what()));
    return false;
  }
}

void MainWindow::askOpen() {
  const QString f = QFileDialog::getExistingDirectory(this, tr("Open session folder"), doc_->folder());
  if (!f.isEmpty()) openSession(f);
}

bool MainWindow::save() {
  if (doc_->folder().isEmpty()) return askSaveAs();
  try {
    doc_->save();
    return true;
  } catch (const std::exception& e) {
    reportError(tr("Save session"), QString::fromStdString(e.what()));
    return false;
  }
}

bool MainWindow::askSaveAs() {
  const QString f = QFileDialog::getExistingDirectory(this, tr("Save session into folder"), doc_->folder());
  return !f.isEmpty() && saveSessionAs(f);
}

QStringList MainWindow::pageNames() const {
  QStringList l;
  for (int i = 0; i < nav_->count(); ++i) l << nav_->item(i)->text();
  return l;
}
int MainWindow::pageCount() const { return stack_->count(); }
void MainWindow::showPage(int index) { nav_->setCurrentRow(index); }
int MainWindow::currentPage() const { return stack_->currentIndex(); }
QWidget* MainWindow::page(int index) const { return stack_->widget(index); }

void MainWindow::closeEvent(QCloseEvent* e) {
  if (interactive_ && doc_->isModified()) {
    const auto b = QMessageBox::question(this, tr("Unsaved changes"), tr("Save the changes to the session?"),
                                         QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (b == QMessageBox::Cancel || (b == QMessageBox::Save && !save())) {
      e->ignore();
      return;
    }
  }
  e->accept();
}

}  // namespace spud::gui
