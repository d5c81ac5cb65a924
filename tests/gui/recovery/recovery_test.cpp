// Autosave and crash recovery of the main window (Qt Test, offscreen). The test runs
// copies of itself as the "crashing" SpudLab: a child opens the default session, edits
// the hull mass, autosaves, and is killed with SIGKILL (or quits normally). The next
// window must offer exactly that edit back, never a live window's file, and a normal exit
// must leave nothing to offer.
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <cstring>
#include <iostream>
#include <memory>

#include "app/gui/main_window.h"
#include "app/gui/recovery_store.h"
#include "app/gui/session_document.h"

using spud::gui::MainWindow;
using spud::gui::RecoveryStore;

namespace {

QString defaultSession() { return QString(SPUDLAB_RESOURCE_DIR) + "/sessions/default"; }
constexpr double kEditedHullMass = 12.345;

// The recovery folder depends on the application's name: the same for every process.
void nameApplication() {
  QApplication::setOrganizationName("SpudLabTest");
  QApplication::setApplicationName("spudlab");
}

// The child: edit, autosave, say so, then either hang until killed or quit normally.
int runChild(bool quitNormally) {
  int argc = 1;
  char name[] = "spudlab-child";
  char* argv[] = {name, nullptr};
  QApplication app(argc, argv);
  nameApplication();
  auto w = std::make_unique<MainWindow>();
  w->setInteractive(false);
  if (!w->openSession(defaultSession())) return 2;
  spud::RigSpec rig = w->document()->session().rig;
  rig.hull.mass = kEditedHullMass;
  w->document()->setRig(rig, "Edit hull mass");
  w->recovery()->setInterval(50);
  QObject::connect(w->recovery(), &RecoveryStore::autosaved, &app, [&](const QString& file) {
    std::cout << "autosaved " << file.toStdString() << std::endl;
    if (quitNormally) {
      w.reset();  // the window goes away as at a normal exit
      app.quit();
    }
  });
  return app.exec();
}

}  // namespace

class RecoveryTest : public QObject {
  Q_OBJECT
  QTemporaryDir home_;

  // Starts a child; returns once it reported its autosave.
  std::unique_ptr<QProcess> startChild(const char* mode) {
    auto p = std::make_unique<QProcess>();
    p->setProgram(QCoreApplication::applicationFilePath());
    p->setArguments({mode});
    p->setProcessChannelMode(QProcess::ForwardedErrorChannel);
    p->start();
    if (!p->waitForStarted(10000)) return nullptr;
    QByteArray out;
    while (!out.contains("autosaved") && p->waitForReadyRead(20000)) out += p->readAllStandardOutput();
    return out.contains("autosaved") ? std::move(p) : nullptr;
  }

 private slots:
  void initTestCase() {
    // Children inherit the environment: every process of this test shares one private
    // application-data folder, away from the user's.
    QVERIFY(home_.isValid());
    qputenv("XDG_DATA_HOME", home_.filePath("data").toUtf8());
    qputenv("XDG_CONFIG_HOME", home_.filePath("config").toUtf8());
    QVERIFY(RecoveryStore::orphaned().empty());
  }

  void killedWindowsEditIsOfferedBackAndRestored() {
    auto child = startChild("--child-hang");
    QVERIFY(child);
    // While it runs, its autosave belongs to a live window: not offered.
    QVERIFY(RecoveryStore::orphaned().empty());
    child->kill();  // SIGKILL: no destructor, no cleanup
    QVERIFY(child->waitForFinished(10000));
    QCOMPARE(child->exitStatus(), QProcess::CrashExit);

    MainWindow w;
    w.setInteractive(false);
    const auto found = w.recoverableSessions();
    QCOMPARE(found.size(), size_t(1));
    QCOMPARE(found[0].sessionFolder, QDir::cleanPath(defaultSession()));
    QVERIFY(found[0].savedAt.isValid());
    QVERIFY(w.restoreRecovery(found[0]));
    QCOMPARE(w.document()->session().rig.hull.mass, kEditedHullMass);
    QVERIFY(w.document()->isModified());               // restored edits are unsaved edits
    QCOMPARE(w.document()->folder(), QDir::cleanPath(defaultSession()));
    QVERIFY(!QFile::exists(found[0].file));            // the dead process's file is gone...
    QVERIFY(QFile::exists(w.recovery()->file()));      // ...this window keeps the edits now
    QVERIFY(RecoveryStore::orphaned().empty());
    // The rest of the session is the session's own (channels, records).
    QCOMPARE(w.document()->session().channels.size(), spud::readSession(defaultSession().toStdString()).channels.size());
  }

  void normalExitLeavesNothingToOffer() {
    auto child = startChild("--child-quit");
    QVERIFY(child);
    QVERIFY(child->waitForFinished(10000));
    QCOMPARE(child->exitStatus(), QProcess::NormalExit);
    QVERIFY(RecoveryStore::orphaned().empty());
  }

  void savingRemovesTheAutosaveAndGarbageIsNotOffered() {
    QTemporaryDir dir;
    MainWindow w;
    w.setInteractive(false);
    QVERIFY(w.openSession(defaultSession()));
    QVERIFY(w.saveSessionAs(dir.filePath("s")));
    spud::RigSpec rig = w.document()->session().rig;
    rig.hull.mass = 3.0;
    w.document()->setRig(rig, "Edit hull mass");
    w.recovery()->autosaveNow();
    QVERIFY(QFile::exists(w.recovery()->file()));
    QVERIFY(w.saveSessionAs(dir.filePath("s")));
    QVERIFY(!QFile::exists(w.recovery()->file()));
    // An unreadable file in the folder (e.g. truncated by a full disk) is left alone, not offered.
    QFile junk(QDir(RecoveryStore::directory()).filePath("session-1.json"));
    QVERIFY(junk.open(QIODevice::WriteOnly));
    junk.write("{\"format\": \"spudlab-recov");
    junk.close();
    QVERIFY(RecoveryStore::orphaned().empty());
    QVERIFY(junk.remove());
  }
};

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "--child-hang") == 0) return runChild(false);
  if (argc == 2 && std::strcmp(argv[1], "--child-quit") == 0) return runChild(true);
  QApplication app(argc, argv);
  nameApplication();
  RecoveryTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "recovery_test.moc"
