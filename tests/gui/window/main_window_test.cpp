// The main window under the offscreen platform (Qt Test): opens the bundled default
// session and walks every page; rig edits are undoable and bad values refused with the
// field named; excitation generation and scope import run in background jobs and fill
// their pages; Save As writes a session that reads back.
#include <QApplication>
#include <QDir>
#include <QComboBox>
#include <QJsonDocument>
#include <QJsonObject>
#include <QElapsedTimer>
#include <QFile>
#include <QTextBrowser>
#include <QListWidget>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include "app/gui/background_job.h"
#include "app/gui/campaign_page.h"
#include "app/gui/channel_map_editor.h"
#include "app/gui/excitation_page.h"
#include "app/gui/impact_tests_editor.h"
#include "app/gui/import_page.h"
#include "app/gui/main_window.h"
#include "app/gui/modes_page.h"
#include "app/gui/plot_widget.h"
#include "app/gui/rig_page.h"
#include "app/gui/session_document.h"
#include "app/gui/session_page.h"
#include "app/gui/shaker_records_editor.h"
#include "pixel_stats.h"

using spud::gui::MainWindow;

class MainWindowTest : public QObject {
  Q_OBJECT
 private:
  QString defaultSession() const { return QString(SPUDLAB_RESOURCE_DIR) + "/sessions/default"; }
  // Opens the default session in `w` and saves it as dir/s, a folder records can be put in;
  // "" if either fails.
  QString savedDefaultSession(MainWindow& w, const QTemporaryDir& dir) const {
    w.setInteractive(false);
    const QString folder = dir.filePath("s");
    return w.openSession(defaultSession()) && w.saveSessionAs(folder) ? folder : QString();
  }
  QString scopeCsv() const { return QString(SPUDLAB_TEST_DATA_DIR) + "/scope/keysight-overflow-markers.csv"; }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);  // recent sessions go to a test settings file
    QApplication::setOrganizationName("SpudLabTest");
  }

  void opensDefaultSessionAndWalksEveryPage() {
    MainWindow w;
    w.setInteractive(false);
    QVERIFY2(w.openSession(defaultSession()), qPrintable(w.lastError()));
    QCOMPARE(QString::fromStdString(w.document()->session().name).left(5), QString("1:210"));
    QVERIFY(!w.document()->isModified());
    w.resize(1200, 800);
    w.show();
    QCOMPARE(w.pageNames(), QStringList({"Session", "Rig", "Excitation", "Import", "Calibration", "Modes", "Identification",
                                       "Diagnosis", "Campaign"}));
    for (int i = 0; i < w.pageCount(); ++i) {
      w.showPage(i);
      QCOMPARE(w.currentPage(), i);
      QVERIFY(w.page(i)->isVisible());
      const QImage shot = w.grab().toImage();
      QCOMPARE(shot.size(), w.size() * shot.devicePixelRatio());
      QVERIFY2(spud::test::darkPixels(shot, shot.rect()) > 500, qPrintable(w.pageNames()[i]));
    }
    // The channel table of the Session page lists the seven channels.
    auto* channels = w.sessionPage()->findChild<QTableWidget*>("channelTable");
    QVERIFY(channels);
    QCOMPARE(channels->rowCount(), 7);
    // The rig drawing and the modes are there.
    QVERIFY(w.rigPage()->drawing()->figure());
    QTRY_VERIFY_WITH_TIMEOUT(w.modesPage()->modeCount() > 0, 20000);
    QVERIFY(w.modesPage()->table()->item(0, 1)->text().toDouble() > 0);
    QVERIFY(w.modesPage()->shapePlot()->figure());
  }

  void rigEditsAreUndoableAndBadValuesRefused() {
    MainWindow w;
    w.setInteractive(false);
    QVERIFY(w.openSession(defaultSession()));
    QTableWidget* legs = w.rigPage()->legTable();
    QCOMPARE(legs->rowCount(), 2);
    const int krColumn = 11;
    QCOMPARE(*w.document()->session().rig.legs[0].support.kr, 550.0);
    legs->item(0, krColumn)->setText("600");
    QCOMPARE(*w.document()->session().rig.legs[0].support.kr, 600.0);
    QVERIFY(w.document()->isModified());
    QCOMPARE(w.document()->undoStack()->count(), 1);
    // Refused: not a number, and a negative length (validateRig names the field).
    w.rigPage()->legTable()->item(0, krColumn)->setText("abc");
    QVERIFY2(w.rigPage()->errorText().contains("rig.legs[0].support.kr"), qPrintable(w.rigPage()->errorText()));
    QCOMPARE(*w.document()->session().rig.legs[0].support.kr, 600.0);
    QCOMPARE(w.rigPage()->legTable()->item(0, krColumn)->text(), QString("600"));  // form reverted
    w.rigPage()->legTable()->item(1, 2)->setText("-1");
    QVERIFY2(w.rigPage()->errorText().contains("legs[1]"), qPrintable(w.rigPage()->errorText()));
    QCOMPARE(w.document()->session().rig.legs[1].length, 0.571);
    w.document()->undoStack()->undo();
    QCOMPARE(*w.document()->session().rig.legs[0].support.kr, 550.0);
    QCOMPARE(w.rigPage()->legTable()->item(0, krColumn)->text(), QString("550"));
    QVERIFY(!w.document()->isModified());
    w.document()->undoStack()->redo();
    QCOMPARE(*w.document()->session().rig.legs[0].support.kr, 600.0);
  }

  void excitationSetIsGeneratedInTheBackgroundAndWritten() {
    MainWindow w;
    w.setInteractive(false);
    QVERIFY(w.openSession(defaultSession()));
    auto* page = w.excitationPage();
    QSignalSpy done(page, &spud::gui::ExcitationPage::generationFinished);
    QSignalSpy progress(page->job(), &spud::gui::BackgroundJob::progress);
    page->generate();
    QVERIFY(page->job()->running());
    QVERIFY(done.wait(30000));
    QCOMPARE(page->generated().size(), std::size_t(10));
    QCOMPARE(page->fileList()->count(), 10);
    QVERIFY(progress.count() >= 1);
    QVERIFY(page->preview()->figure());
    QTemporaryDir tmp;
    QSignalSpy written(page, &spud::gui::ExcitationPage::writeFinished);
    page->writeTo(tmp.path(), false);
    QVERIFY(written.wait(30000));
    QCOMPARE(QDir(tmp.path()).entryList({"*.wav"}).size(), 10);
    QCOMPARE(QDir(tmp.path()).entryList({"*.json"}).size(), 10);
  }

  void scopeCsvImportShowsVendorChannelsAndPlots() {
    MainWindow w;
    w.setInteractive(false);
    QVERIFY(w.openSession(defaultSession()));
    QSignalSpy imported(w.importPage(), &spud::gui::ImportPage::imported);
    w.importPage()->openFile(scopeCsv());
    QVERIFY(imported.wait(20000));
    QVERIFY2(w.importPage()->vendorText().contains("keysight"), qPrintable(w.importPage()->vendorText()));
    QCOMPARE(w.importPage()->channelTable()->rowCount(), 2);
    QVERIFY(w.importPage()->plots()->figure());
    QSignalSpy failed(w.importPage(), &spud::gui::ImportPage::importFailed);
    w.importPage()->openFile("/nonexistent/file.csv");
    QVERIFY(failed.wait(20000));
    QVERIFY(failed.first().first().toString().contains("file.csv"));
  }

  void campaignRunsOnTheDemoShowsTheReportAndCancelsWithinASecond() {
    MainWindow w;
    w.setInteractive(false);
    QVERIFY2(w.openSession(QString(SPUDLAB_RESOURCE_DIR) + "/sessions/demo"), qPrintable(w.lastError()));
    spud::gui::CampaignPage* page = w.campaignPage();
    page->setCliPath(SPUDLAB_CLI);
    QTemporaryDir tmp;
    page->setReportFolder(tmp.filePath("report"));
    page->setQuickRun(true);
    // Cancel: the child process is gone within a second.
    QVERIFY2(page->start(), qPrintable(page->statusText()));
    QTRY_VERIFY_WITH_TIMEOUT(page->steps()->item(0)->text().contains("running") || page->steps()->item(1)->text().contains("running"), 10000);
    QElapsedTimer t;
    t.start();
    page->cancel();
    QTRY_VERIFY_WITH_TIMEOUT(!page->running(), 1000);
    QVERIFY(t.elapsed() < 1000);
    QVERIFY(page->statusText().contains("Cancelled"));
    // A whole (quick) run: every step ok, the verdict and the report shown; the optimizer
    // chosen reaches both identifications.
    auto* optimizer = page->findChild<QComboBox*>("campaignOptimizer");
    QVERIFY(optimizer != nullptr);
    optimizer->setCurrentIndex(optimizer->findData("cmaes"));
    QSignalSpy done(page, &spud::gui::CampaignPage::finished);
    QVERIFY(page->start());
    QVERIFY(done.wait(240000));
    QCOMPARE(done.takeFirst().at(0).toBool(), true);
    for (int i = 0; i < page->steps()->count(); ++i) QVERIFY2(page->steps()->item(i)->text().endsWith(": ok"), qPrintable(page->steps()->item(i)->text()));
    QVERIFY(page->report()->toPlainText().contains("leg_hull_joint"));
    QVERIFY(QFile::exists(tmp.filePath("report/report.html")));
    {
      QFile f(tmp.filePath("report/campaign.json"));
      QVERIFY(f.open(QIODevice::ReadOnly));
      const QJsonObject campaign = QJsonDocument::fromJson(f.readAll()).object();
      QCOMPARE(campaign["options"].toObject()["optimizer"].toString(), QString("cmaes"));
    }
    // An unsaved edit is refused: the campaign runs on the session on disk.
    spud::RigSpec rig = w.document()->session().rig;
    rig.hull.mass *= 1.01;
    w.document()->setRig(rig, "hull mass");
    QVERIFY(!page->start());
    QVERIFY(page->statusText().contains("Save the session first"));
  }

  void channelMapEditsAreCheckedUndoableAndSaved() {
    using spud::gui::ChannelMapEditor;
    MainWindow w;
    w.setInteractive(false);
    QVERIFY(w.openSession(defaultSession()));
    ChannelMapEditor* map = w.sessionPage()->channelMap();
    const auto original = w.document()->session().channels;
    // An accepted edit is one undo step and marks the session modified.
    QVERIFY(map->editCell(1, ChannelMapEditor::Sensitivity, "512.5"));
    QCOMPARE(w.document()->session().channels[1].sensitivity, 512.5);
    QVERIFY(w.document()->isModified());
    QVERIFY(map->editCell(1, ChannelMapEditor::Sign, "-1"));
    QCOMPARE(w.document()->session().channels[1].sign, -1.0);
    // What the session file would refuse is refused with the field named, and not applied.
    QVERIFY(!map->editCell(2, ChannelMapEditor::Unit, "furlongs/fortnight"));
    QVERIFY2(map->statusText().contains("channels[2].unit"), qPrintable(map->statusText()));
    QCOMPARE(map->table()->item(2, ChannelMapEditor::Unit)->text(), QString::fromStdString(original[2].unit));
    QVERIFY(!map->editCell(3, ChannelMapEditor::Channel, QString::fromStdString(original[0].channel)));
    QVERIFY2(map->statusText().contains("mapped twice"), qPrintable(map->statusText()));
    QVERIFY(!map->editCell(4, ChannelMapEditor::Height, "7.5"));  // above the leg
    QVERIFY2(map->statusText().contains("channels[4].at"), qPrintable(map->statusText()));
    QVERIFY(!map->editCell(4, ChannelMapEditor::Sensitivity, "fast"));
    // The sensor library fills in sensitivity and unit.
    QVERIFY(map->useSensor(4, "dytran-3293A-z"));
    QCOMPARE(w.document()->session().channels[4].sensitivity, 529.3);
    QCOMPARE(w.document()->session().channels[4].unit, std::string("mV/g"));
    QVERIFY(map->addChannel());
    QCOMPARE(map->table()->rowCount(), static_cast<int>(original.size()) + 1);
    QVERIFY(map->removeChannel(0));
    QCOMPARE(w.document()->session().channels.front().channel, original[1].channel);
    // Undo walks back through every step to the file's map.
    for (int i = 0; i < 5; ++i) w.document()->undoStack()->undo();
    QCOMPARE(w.document()->session().channels.size(), original.size());
    QCOMPARE(w.document()->session().channels[1].sensitivity, original[1].sensitivity);
    QCOMPARE(w.document()->session().channels[1].sign, original[1].sign);
    QVERIFY(!w.document()->isModified());
    // Redo one step, save, read back.
    w.document()->undoStack()->redo();
    QTemporaryDir dir;
    QVERIFY(w.saveSessionAs(dir.filePath("s")));
    const spud::Session back = spud::readSession(dir.filePath("s").toStdString());
    QCOMPARE(back.channels[1].sensitivity, 512.5);
    QCOMPARE(back.channels.size(), original.size());
  }

  void shakerRecordsArePairedWithTheirDriveWavsInsideTheSessionFolder() {
    using spud::gui::ShakerRecordsEditor;
    QTemporaryDir dir;
    MainWindow w;
    const QString folder = savedDefaultSession(w, dir);
    QVERIFY(!folder.isEmpty());
    QVERIFY(QDir(folder).mkpath("dynamic") && QDir(folder).mkpath("excitation"));
    for (const QString& f : {folder + "/dynamic/F01.csv", folder + "/excitation/force01.wav", dir.filePath("outside.csv")}) {
      QFile file(f);
      QVERIFY(file.open(QIODevice::WriteOnly));
    }
    ShakerRecordsEditor* rec = w.importPage()->shakerRecords();
    const int before = rec->table()->rowCount();
    QVERIFY2(rec->addRecord(folder + "/dynamic/F01.csv", folder + "/excitation/force01.wav"), qPrintable(rec->statusText()));
    const auto& tests = w.document()->session().dynamicTests;
    QCOMPARE(rec->table()->rowCount(), before + 1);
    QCOMPARE(tests.back().record, std::string("dynamic/F01.csv"));  // relative to the folder
    QCOMPARE(tests.back().excitation, std::string("excitation/force01.wav"));
    // A file outside the folder, a missing file and a label used twice are refused.
    QVERIFY(!rec->addRecord(dir.filePath("outside.csv"), {}));
    QVERIFY2(rec->statusText().contains("leaves the session folder"), qPrintable(rec->statusText()));
    QVERIFY(!rec->addRecord(folder + "/dynamic/F99.csv", {}));
    QVERIFY2(rec->statusText().contains("no file"), qPrintable(rec->statusText()));
    QVERIFY(!rec->addRecord(folder + "/dynamic/F01.csv", {}, QString::fromStdString(tests.back().label)));
    QVERIFY2(rec->statusText().contains("used twice"), qPrintable(rec->statusText()));
    QVERIFY(rec->setLabel(before, "F1-repeat"));
    QCOMPARE(w.document()->session().dynamicTests.back().label, std::string("F1-repeat"));
    QVERIFY(w.saveSessionAs(folder));
    const spud::Session back = spud::readSession(folder.toStdString());
    QCOMPARE(back.dynamicTests.size(), size_t(before + 1));
    QCOMPARE(back.dynamicTests.back().excitation, std::string("excitation/force01.wav"));
    QCOMPARE(back.dynamicTests.back().label, std::string("F1-repeat"));
    QVERIFY(rec->removeRecord(before));
    w.document()->undoStack()->undo();  // the removal
    QCOMPARE(w.document()->session().dynamicTests.size(), size_t(before + 1));
  }

  void hammerRecordsAndTheirChannelsAreEditedAgainstTheRecordItself() {
    using spud::gui::ImpactTestsEditor;
    QTemporaryDir dir;
    MainWindow w;
    const QString folder = savedDefaultSession(w, dir);
    QVERIFY(!folder.isEmpty());
    QVERIFY(QDir(folder).mkpath("impact"));
    const QString demoHit = QString(SPUDLAB_RESOURCE_DIR) + "/sessions/demo/impact/hit01.csv";  // CH1, CH2, CH7
    QVERIFY(QFile::copy(demoHit, folder + "/impact/hit01.csv"));
    QVERIFY(QFile::copy(demoHit, folder + "/impact/hit02.csv"));
    QVERIFY(QFile::copy(demoHit, dir.filePath("outside.csv")));
    ImpactTestsEditor* hammer = w.importPage()->hammerRecords();
    QSignalSpy changed(w.document(), &spud::gui::SessionDocument::impactTestsChanged);
    const auto& tests = w.document()->session().impactTests;
    const std::size_t before = tests.size();
    QVERIFY2(hammer->addRecord(folder + "/impact/hit01.csv", {"CH2", "CH7"}), qPrintable(hammer->statusText()));
    QCOMPARE(tests.back().record, std::string("impact/hit01.csv"));  // relative to the folder
    QCOMPARE(tests.back().channels, (std::vector<std::string>{"CH2", "CH7"}));
    // Without channels, a new record takes those of the previous one.
    QVERIFY2(hammer->addRecord(folder + "/impact/hit02.csv"), qPrintable(hammer->statusText()));
    QCOMPARE(tests.back().channels, (std::vector<std::string>{"CH2", "CH7"}));
    QCOMPARE(hammer->table()->rowCount(), static_cast<int>(before + 2));
    QCOMPARE(changed.count(), 2);
    // Refused, each with its reason: a channel the record does not hold, a channel named
    // twice, a file outside the folder, a missing file.
    const int row = static_cast<int>(before + 1);
    QVERIFY(!hammer->setChannels(row, {"CH2", "CH5"}));
    QVERIFY2(hammer->statusText().contains("impact_tests[" + QString::number(row) + "].channels: no channel 'CH5' in impact/hit02.csv (it holds CH1, CH2, CH7)"),
             qPrintable(hammer->statusText()));
    QVERIFY(!hammer->setChannels(row, {"CH2", "CH2"}));
    QVERIFY2(hammer->statusText().contains("named twice"), qPrintable(hammer->statusText()));
    QVERIFY(!hammer->addRecord(dir.filePath("outside.csv")));
    QVERIFY2(hammer->statusText().contains("leaves the session folder"), qPrintable(hammer->statusText()));
    QVERIFY(!hammer->addRecord(folder + "/impact/hit09.csv"));
    QVERIFY2(hammer->statusText().contains("hit09.csv"), qPrintable(hammer->statusText()));
    QCOMPARE(tests.size(), before + 2);
    // An edit through the table's cell, as the technician types it.
    hammer->table()->item(row, 1)->setText("CH1, CH2");
    QTRY_COMPARE(tests.back().channels, (std::vector<std::string>{"CH1", "CH2"}));
    // Saved and read back by the session reader; undo walks back to the file's list.
    QVERIFY(w.saveSessionAs(folder));
    const spud::Session back = spud::readSession(folder.toStdString());
    QCOMPARE(back.impactTests.size(), before + 2);
    QCOMPARE(back.impactTests.back().channels, (std::vector<std::string>{"CH1", "CH2"}));
    QVERIFY(hammer->removeRecord(row));
    QCOMPARE(tests.size(), before + 1);
    for (int i = 0; i < 4; ++i) w.document()->undoStack()->undo();
    QCOMPARE(tests.size(), before);
  }

  void saveAsWritesASessionThatReadsBack() {
    MainWindow w;
    w.setInteractive(false);
    QVERIFY(w.openSession(defaultSession()));
    w.rigPage()->legTable()->item(0, 11)->setText("700");
    QTemporaryDir tmp;
    const QString folder = tmp.filePath("copy");
    QVERIFY2(w.saveSessionAs(folder), qPrintable(w.lastError()));
    QVERIFY(!w.document()->isModified());
    MainWindow w2;
    w2.setInteractive(false);
    QVERIFY(w2.openSession(folder));
    QCOMPARE(*w2.document()->session().rig.legs[0].support.kr, 700.0);
    QCOMPARE(w2.document()->session().channels.size(), std::size_t(7));
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
