// The calibration page on the demo session (Qt Test, offscreen): the static tables hold
// what the readers read and show the fits the calibration functions (and `spudlab-cli
// calibrate`) give; editing a cell refits; a bad import shows the reader's message and
// keeps the table; the impact view shows the CLI's peaks on a drawn spectrum; the model
// calibration dry run writes nothing, shows the CLI's numbers and applies undoably; a
// session without those data shows what is missing.
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QListWidget>
#include <QTabWidget>
#include <QTest>

#include <nlohmann/json.hpp>

#include "app/gui/background_job.h"
#include "app/gui/calibration_page.h"
#include "app/gui/impact_panel.h"
#include "app/gui/model_calibration_panel.h"
#include "app/gui/plot_widget.h"
#include "app/gui/session_document.h"
#include "app/gui/static_test_panel.h"
#include "app/plot/line_plot.h"
#include "app/plot/plot_style.h"
#include "app/plot/render.h"
#include "calibration/impact/impact_analysis.h"
#include "calibration/impact/scope_impact_record.h"
#include "calibration/impact/session_peak_hints.h"
#include "calibration/static/leg_calibration.h"
#include "calibration/static/legs_csv.h"
#include "calibration/static/spring_calibration.h"
#include "calibration/static/springs_csv.h"
#include "core/util/error.h"
#include "pixel_stats.h"
#include "support/sanitizer_slowdown.h"
#include "support/cli_run.h"

using namespace spud;
using gui::CalibrationPage;
using gui::SessionDocument;

namespace {

QString demoFolder() { return QString(SPUDLAB_RESOURCE_DIR) + "/sessions/demo"; }
std::string demoFile(const std::string& rel) { return demoFolder().toStdString() + "/" + rel; }

QByteArray fileBytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeFile(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(bytes);
}

// The figure as a PNG would show it: not blank, and with pixels of the curve's colour.
void checkDrawn(const gui::PlotWidget* plot, const QColor& curve, int minCurvePixels, const char* what) {
  QVERIFY2(plot->figure(), what);
  const QImage img = plot::renderImage(*plot->figure(), {800, 500});
  QVERIFY2(test::nonWhitePixels(img) > 8000, what);
  const int n = test::pixelsNear(img, curve, 30);
  QVERIFY2(n >= minCurvePixels, qPrintable(QString("%1: %2 curve-coloured pixels").arg(what).arg(n)));
}

double userValue(const QTableWidget* t, int row, int column) { return t->item(row, column)->data(Qt::UserRole).toDouble(); }

}  // namespace

class CalibrationPageTest : public QObject {
  Q_OBJECT
 private slots:
  void staticTablesHoldWhatTheReadersReadAndTheFitsOfTheCli() {
    SessionDocument doc;
    doc.open(demoFolder());
    CalibrationPage page(&doc);
    // Springs: one editor row per load step the reader reads, K per support as
    // calibrateSprings gives it (session's half plate length) and as the CLI prints it.
    const auto springs = cal::readSpringsCsv(std::filesystem::path(demoFile("static/springs.csv")));
    int steps = 0;
    for (const auto& s : springs) steps += static_cast<int>(s.steps.size());
    gui::StaticTestPanel* sp = page.springsPanel();
    QVERIFY(sp->hasTable());
    QCOMPARE(sp->dataTable()->rowCount(), steps);
    QCOMPARE(sp->dataTable()->columnCount(), 4);
    cal::SpringCalibrationOptions so;
    so.halfLength = doc.session().staticTests.halfPlateLength;
    const auto springFit = cal::calibrateSprings(springs, so, "springs.csv");
    QCOMPARE(sp->estimatesTable()->rowCount(), static_cast<int>(springFit.size()));
    const test::CliRun cli = test::runCli("calibrate springs " + demoFile("static/springs.csv") + " --half-length 0.065 --json");
    QCOMPARE(cli.rc, 0);
    const auto cliJson = nlohmann::json::parse(cli.out);
    for (int k = 0; k < static_cast<int>(springFit.size()); ++k) {
      QCOMPARE(sp->estimatesTable()->item(k, 0)->text(), QString::fromStdString(springFit[k].name));
      QCOMPARE(userValue(sp->estimatesTable(), k, 1), springFit[k].fit.slope.value);
      QCOMPARE(userValue(sp->estimatesTable(), k, 2), springFit[k].fit.slope.stdError);
      QCOMPARE(userValue(sp->estimatesTable(), k, 1), cliJson["supports"][k]["K_Nm_per_rad"].get<double>());
    }
    checkDrawn(sp->fitPlot(), plot::seriesColour(0), 150, "springs fit");
    checkDrawn(sp->residualPlot(), plot::seriesColour(0), 30, "springs residuals");

    // Legs: one row per dead-weight step, the chosen estimate as calibrateLegs gives it.
    const auto legs = cal::readLegsCsv(std::filesystem::path(demoFile("static/legs.csv")));
    gui::StaticTestPanel* lp = page.legsPanel();
    QCOMPARE(lp->dataTable()->rowCount(), static_cast<int>(legs.size()));
    cal::LegCalibrationOptions lo;
    lo.gravity = doc.session().staticTests.gravity;
    const cal::LegCalibration legFit = cal::calibrateLegs(legs, lo, "legs.csv");
    QCOMPARE(lp->estimatesTable()->rowCount(), static_cast<int>(legFit.estimates.size()));
    int chosenRow = -1;
    for (int r = 0; r < lp->estimatesTable()->rowCount(); ++r)
      if (lp->estimatesTable()->item(r, 5)->text() == "yes") chosenRow = r;
    QVERIFY(chosenRow >= 0);
    QCOMPARE(lp->estimatesTable()->item(chosenRow, 0)->text(), QString::fromStdString(legFit.chosen));
    QCOMPARE(userValue(lp->estimatesTable(), chosenRow, 1), legFit.estimate(legFit.chosen).fit.slope.value);
    QCOMPARE(userValue(lp->estimatesTable(), chosenRow, 2), legFit.estimate(legFit.chosen).fit.slope.stdError);
    checkDrawn(lp->fitPlot(), plot::seriesColour(0), 30, "legs fit (points)");
    checkDrawn(lp->fitPlot(), plot::seriesColour(1), 150, "legs fit (origin line)");
    checkDrawn(lp->residualPlot(), plot::seriesColour(0), 30, "legs residuals");
  }

  void editingACellRefitsAndABadCellNamesItsLine() {
    SessionDocument doc;
    doc.open(demoFolder());
    CalibrationPage page(&doc);
    gui::StaticTestPanel* lp = page.legsPanel();
    QSignalSpy refitted(lp, &gui::StaticTestPanel::refitted);
    // Row 0 is file line 2: test,mass_kg,d1_mm,d2_mm = 1,1,0.177,0.167.
    QCOMPARE(lp->dataTable()->verticalHeaderItem(0)->text(), QString("2"));
    QCOMPARE(lp->dataTable()->item(0, 2)->text(), QString("0.177"));
    lp->dataTable()->item(0, 2)->setText("0.190");
    QCOMPARE(refitted.count(), 1);
    QCOMPARE(refitted.takeFirst().at(0).toBool(), true);
    std::string text = test::slurp(demoFile("static/legs.csv"));
    text.replace(text.find("1,1,0.177"), 9, "1,1,0.190");
    cal::LegCalibrationOptions lo;
    const cal::LegCalibration edited = cal::calibrateLegs(cal::readLegsCsv(cal::CsvTable::parse(text, "legs.csv")), lo, "legs.csv");
    QCOMPARE(userValue(lp->estimatesTable(), 0, 1), edited.estimates[0].fit.slope.value);
    // A cell that is not a number: the reader's message names the file line.
    lp->dataTable()->item(3, 1)->setText("abc");
    QCOMPARE(refitted.takeFirst().at(0).toBool(), false);
    QVERIFY2(lp->statusText().contains("legs.csv line 5") && lp->statusText().contains("abc"), qPrintable(lp->statusText()));
    QCOMPARE(userValue(lp->estimatesTable(), 0, 1), edited.estimates[0].fit.slope.value);  // the last fit stays
  }

  void aBadImportShowsTheReadersMessageAndKeepsTheTable() {
    SessionDocument doc;
    doc.open(demoFolder());
    CalibrationPage page(&doc);
    gui::StaticTestPanel* sp = page.springsPanel();
    const int rows = sp->dataTable()->rowCount();
    const QString firstCell = sp->dataTable()->item(0, 1)->text();
    const double K = userValue(sp->estimatesTable(), 0, 1);
    QTemporaryDir tmp;
    const QString bad = tmp.filePath("springs_bad.csv");
    writeFile(bad, "support,force_kN,d1_mm,d2_mm\nA,0.2,1.5,1.5\nA,0.4,x3.1,3.0\nA,0.6,4.6,4.6\n");
    std::string expected;
    try {
      cal::readSpringsCsv(std::filesystem::path(bad.toStdString()));
    } catch (const InputError& e) {
      expected = e.what();
    }
    QVERIFY(expected.find("springs_bad.csv line 3") != std::string::npos);
    QVERIFY(!sp->importFile(bad));
    QVERIFY2(sp->statusText().contains(QString::fromStdString(expected).toHtmlEscaped()), qPrintable(sp->statusText()));
    QCOMPARE(sp->dataTable()->rowCount(), rows);
    QCOMPARE(sp->dataTable()->item(0, 1)->text(), firstCell);
    QCOMPARE(userValue(sp->estimatesTable(), 0, 1), K);
    // A missing column: the reader's message too.
    const QString noColumn = tmp.filePath("springs_short.csv");
    writeFile(noColumn, "support,force_kN,d1_mm\nA,0.2,1.5\n");
    QVERIFY(!sp->importFile(noColumn));
    QVERIFY2(sp->statusText().contains("missing column"), qPrintable(sp->statusText()));
    QCOMPARE(sp->dataTable()->rowCount(), rows);
    // A good one replaces the table.
    const QString good = tmp.filePath("springs_good.csv");
    writeFile(good, "support,force_kN,d1_mm,d2_mm\nD,0.2,1.5,1.5\nD,0.4,3.1,3.0\nD,0.6,4.6,4.6\n");
    QVERIFY2(sp->importFile(good), qPrintable(sp->statusText()));
    QCOMPARE(sp->dataTable()->rowCount(), 3);
    QCOMPARE(sp->estimatesTable()->rowCount(), 1);
    QCOMPARE(sp->estimatesTable()->item(0, 0)->text(), QString("D"));
  }

  void aSessionTableTheReaderRefusesIsShownForCorrection() {
    QTemporaryDir tmp;
    const QString folder = tmp.filePath("session");
    QVERIFY(QDir().mkpath(folder + "/static"));
    QVERIFY(QFile::copy(demoFolder() + "/session.json", folder + "/session.json"));
    QVERIFY(QFile::copy(demoFolder() + "/static/springs.csv", folder + "/static/springs.csv"));
    QByteArray legs = fileBytes(demoFolder() + "/static/legs.csv");
    legs.replace("1,4,0.663,0.684", "1,4,0.663,zero");    // line 5: not a number
    writeFile(folder + "/static/legs.csv", legs);
    SessionDocument doc;
    doc.open(folder);
    CalibrationPage page(&doc);
    gui::StaticTestPanel* lp = page.legsPanel();
    QVERIFY(lp->hasTable());
    QCOMPARE(lp->dataTable()->rowCount(), 10);
    QVERIFY2(lp->statusText().contains("legs.csv line 5"), qPrintable(lp->statusText()));
    QVERIFY(!lp->fitPlot()->figure());
    QCOMPARE(lp->estimatesTable()->rowCount(), 0);
    QSignalSpy refitted(lp, &gui::StaticTestPanel::refitted);
    lp->dataTable()->item(3, 3)->setText("0.684");  // corrected here: fitted
    QCOMPARE(refitted.takeFirst().at(0).toBool(), true);
    QVERIFY(lp->fitPlot()->figure());
    QCOMPARE(lp->estimatesTable()->rowCount(), 3);
  }

  void aSessionWithoutTheDataSaysWhatIsMissing() {
    SessionDocument doc;
    doc.open(QString(SPUDLAB_RESOURCE_DIR) + "/sessions/default");  // rig only: no static, impact or shaker data
    CalibrationPage page(&doc);
    for (gui::StaticTestPanel* p : {page.springsPanel(), page.legsPanel()}) {
      QVERIFY(!p->hasTable());
      QCOMPARE(p->dataTable()->rowCount(), 0);
      QCOMPARE(p->statusText(), p->placeholderText());
      QVERIFY(!p->fitPlot()->figure());
    }
    QVERIFY(page.springsPanel()->placeholderText().contains("static_tests.springs"));
    QVERIFY(page.legsPanel()->placeholderText().contains("static_tests.legs"));
    QVERIFY(!page.impactPanel()->job()->running());
    QCOMPARE(page.impactPanel()->statusText(), page.impactPanel()->placeholderText());
    QVERIFY(page.impactPanel()->placeholderText().contains("impact_tests"));
    QVERIFY(!page.impactPanel()->spectrumPlot()->figure());
    QVERIFY(!page.modelPanel()->runButton()->isEnabled());
    QVERIFY(!page.modelPanel()->calibrate());
    QVERIFY(page.modelPanel()->statusText().contains("nothing to calibrate"));
    // The demo replaces it: everything reloads.
    QSignalSpy analysed(page.impactPanel(), &gui::ImpactPanel::analysed);
    doc.open(demoFolder());
    QVERIFY(page.springsPanel()->hasTable());
    QVERIFY(page.modelPanel()->runButton()->isEnabled());
    QVERIFY(analysed.wait(20000 * test::kSanitizerSlowdown));
  }

  void impactRecordsShowTheCliPeaksOnTheSpectrum() {
    SessionDocument doc;
    doc.open(demoFolder());
    CalibrationPage page(&doc);
    gui::ImpactPanel* ip = page.impactPanel();
    QSignalSpy analysed(ip, &gui::ImpactPanel::analysed);
    QVERIFY(ip->job()->running());  // in the background
    QVERIFY(analysed.wait(20000 * test::kSanitizerSlowdown));
    QCOMPARE(analysed.takeFirst().at(0).toBool(), true);
    const Session& s = doc.session();
    QCOMPARE(ip->recordList()->count(), static_cast<int>(s.impactTests.size()) + 1);
    // Entry 0 is every record together: the CLI's numbers.
    std::vector<cal::ImpactRecord> records;
    std::vector<std::string> warnings;
    for (std::size_t i = 0; i < s.impactTests.size(); ++i)
      records.push_back(cal::importImpactRecord(s.resolve(s.impactTests[i].record, "record"), s.impactTests[i].channels, "", warnings));
    const cal::ImpactSummary all = cal::analyseImpacts(records, {});
    const test::CliRun cli = test::runCli("impact --session " + demoFolder().toStdString() + " --json");
    QCOMPARE(cli.rc, 0);
    const auto cliJson = nlohmann::json::parse(cli.out);
    QCOMPARE(ip->recordList()->currentRow(), 0);
    QTableWidget* peaks = ip->peakTable();
    QCOMPARE(peaks->rowCount(), static_cast<int>(all.modes.size()));
    QCOMPARE(peaks->rowCount(), static_cast<int>(cliJson["modes"].size()));
    for (int m = 0; m < peaks->rowCount(); ++m) {
      QCOMPARE(userValue(peaks, m, 1), all.modes[m].frequency);
      QCOMPARE(userValue(peaks, m, 3), all.modes[m].dampingRatio);
      QCOMPARE(userValue(peaks, m, 1), cliJson["modes"][m]["frequency_hz"].get<double>());
      QCOMPARE(userValue(peaks, m, 3), cliJson["modes"][m]["damping_ratio"].get<double>());
    }
    checkDrawn(ip->spectrumPlot(), plot::seriesColour(0), 300, "impact spectrum");
    const QImage img = plot::renderImage(*ip->spectrumPlot()->figure(), {800, 500});
    QVERIFY2(test::pixelsNear(img, plot::warningColour(), 40) > 20, "the picked peaks are marked");
    // One record on its own: its own analysis.
    ip->selectEntry(1);
    const cal::ImpactSummary one = cal::analyseImpacts({records[0]}, {});
    QCOMPARE(peaks->rowCount(), static_cast<int>(one.modes.size()));
    QCOMPARE(userValue(peaks, 0, 1), one.modes[0].frequency);
    QVERIFY(ip->spectrumPlot()->figure());
  }

  void aPeakMovedOnTheSpectrumIsASessionEditEveryConsumerUses() {
    SessionDocument doc;
    doc.open(demoFolder());
    CalibrationPage page(&doc);
    gui::ImpactPanel* ip = page.impactPanel();
    QSignalSpy analysed(ip, &gui::ImpactPanel::analysed);
    QVERIFY(analysed.wait(20000 * test::kSanitizerSlowdown));
    const std::vector<cal::ModeEstimate> automatic = ip->entries().at(0).summary->modes;
    QCOMPARE(automatic.size(), size_t(2));
    // A click at 150 Hz moves the nearest peak (the ~255 Hz one, on a log axis) there.
    QVERIFY(ip->pickPeakAt(150.0));
    const std::vector<double> hints = cal::sessionPeakHints(doc.session());
    QCOMPARE(hints.size(), size_t(2));
    QCOMPARE(hints[1], 150.0);
    QVERIFY(doc.isModified());
    QVERIFY(analysed.wait(20000 * test::kSanitizerSlowdown));
    const auto& moved = ip->entries().at(0).summary->modes;
    QCOMPARE(moved.size(), size_t(2));
    QVERIFY2(std::abs(moved[1].quadraticFrequency - 150.0) < 3.0, qPrintable(QString::number(moved[1].quadraticFrequency)));
    QVERIFY(std::abs(moved[0].frequency - automatic[0].frequency) < 1e-9 * automatic[0].frequency);
    // The same picks through the library directly (what impact --session and the model
    // calibration do with the saved session): the same numbers.
    const Session& s = doc.session();
    std::vector<cal::ImpactRecord> records;
    std::vector<std::string> warnings;
    for (std::size_t i = 0; i < s.impactTests.size(); ++i)
      records.push_back(cal::importImpactRecord(s.resolve(s.impactTests[i].record, "record"), s.impactTests[i].channels, "", warnings));
    cal::ImpactOptions o;
    o.peakHintsHz = hints;
    const cal::ImpactSummary direct = cal::analyseImpacts(records, o);
    QCOMPARE(direct.modes[1].frequency, moved[1].frequency);
    QCOMPARE(sessionToJson(s)["impact_analysis"]["peak_hints_hz"].size(), size_t(2));  // saved with the session
    // Undo: the automatic peaks again.
    doc.undoStack()->undo();
    QVERIFY(cal::sessionPeakHints(doc.session()).empty());
    QVERIFY(analysed.wait(20000 * test::kSanitizerSlowdown));
    QCOMPARE(ip->entries().at(0).summary->modes[1].frequency, automatic[1].frequency);
    QVERIFY(!doc.isModified());
    // A real click on the drawn spectrum picks the frequency under the pointer.
    page.resize(1100, 700);
    page.show();
    page.tabs()->setCurrentWidget(ip);
    QVERIFY(QTest::qWaitForWindowExposed(&page));
    gui::PlotWidget* plotW = ip->spectrumPlot();
    const QPoint at(plotW->width() / 2, plotW->height() / 2);
    const double expected = dynamic_cast<const plot::LinePlot&>(*plotW->figure()).xAt(QRectF(plotW->rect()), at.x());
    QTest::mouseClick(plotW, Qt::LeftButton, {}, at);
    const std::vector<double> clicked = cal::sessionPeakHints(doc.session());
    QVERIFY(std::find(clicked.begin(), clicked.end(), expected) != clicked.end());
    QVERIFY(expected > 1.0 && expected < 1000.0);
    // A drag from the other pick (the one the click did not move) to an eighth of the
    // width further right moves that pick there and leaves the clicked one where it was.
    QVERIFY(analysed.wait(20000 * test::kSanitizerSlowdown));
    const auto& fig = dynamic_cast<const plot::LinePlot&>(*plotW->figure());
    double lowPeak = 0.0;
    for (const cal::ModeEstimate& m : ip->entries().at(0).summary->modes)
      if (lowPeak == 0.0 || std::abs(std::log(m.quadraticFrequency / expected)) > std::abs(std::log(lowPeak / expected)))
        lowPeak = m.quadraticFrequency;
    int fromX = 0;  // the pixel column nearest the low peak
    for (int x = 0; x < plotW->width(); ++x)
      if (std::abs(std::log(fig.xAt(QRectF(plotW->rect()), x) / lowPeak)) <
          std::abs(std::log(fig.xAt(QRectF(plotW->rect()), fromX) / lowPeak)))
        fromX = x;
    const QPoint to(fromX + plotW->width() / 8, at.y());
    const double target = fig.xAt(QRectF(plotW->rect()), to.x());
    QTest::mousePress(plotW, Qt::LeftButton, {}, QPoint(fromX, at.y()));
    QTest::mouseRelease(plotW, Qt::LeftButton, {}, to);
    const std::vector<double> dragged = cal::sessionPeakHints(doc.session());
    QVERIFY(std::find(dragged.begin(), dragged.end(), target) != dragged.end());
    QVERIFY(std::find(dragged.begin(), dragged.end(), expected) != dragged.end());  // the other pick stays
  }

  void modelCalibrationDryRunWritesNothingAndAppliesUndoably() {
    QTemporaryDir tmp;
    // A copy of the demo's manifest and tables (no shaker records needed): a dry run must
    // leave its session.json untouched.
    const QString folder = tmp.filePath("session");
    QVERIFY(QDir().mkpath(folder + "/static") && QDir().mkpath(folder + "/impact"));
    for (const char* f : {"session.json", "static/springs.csv", "static/legs.csv", "impact/hit01.csv", "impact/hit02.csv", "impact/hit03.csv"})
      QVERIFY(QFile::copy(demoFolder() + "/" + f, folder + "/" + f));
    const QByteArray manifest = fileBytes(folder + "/session.json");
    SessionDocument doc;
    doc.open(folder);
    CalibrationPage page(&doc);
    gui::ModelCalibrationPanel* mp = page.modelPanel();
    QSignalSpy done(mp, &gui::ModelCalibrationPanel::calibrated);
    QVERIFY(mp->calibrate());
    QVERIFY(mp->job()->running());
    QVERIFY(!mp->calibrate());  // one at a time
    QVERIFY(done.wait(60000 * test::kSanitizerSlowdown));
    QVERIFY2(done.takeFirst().at(0).toBool(), qPrintable(mp->statusText()));
    QCOMPARE(fileBytes(folder + "/session.json"), manifest);
    QVERIFY(!doc.isModified());
    // The same numbers as the CLI's dry run.
    const test::CliRun cli = test::runCli("calibrate model " + folder.toStdString() + " --dry-run --json");
    QCOMPARE(cli.rc, 0);
    const auto j = nlohmann::json::parse(cli.out);
    QCOMPARE(mp->parameterTable()->rowCount(), static_cast<int>(j["parameters"].size()));
    QCOMPARE(mp->parameterTable()->item(0, 0)->text(), QString::fromStdString(j["parameters"][0]["name"].get<std::string>()));
    QCOMPARE(userValue(mp->parameterTable(), 0, 3), j["parameters"][0]["value"].get<double>());
    QCOMPARE(userValue(mp->parameterTable(), 0, 4), j["parameters"][0]["std_error"].get<double>());
    QCOMPARE(mp->residualTable()->rowCount(), static_cast<int>(j["residuals"].size()));
    for (int r = 0; r < mp->residualTable()->rowCount(); ++r) {
      QCOMPARE(userValue(mp->residualTable(), r, 2), j["residuals"][r]["measured"].get<double>());
      QCOMPARE(userValue(mp->residualTable(), r, 4), j["residuals"][r]["model_before"].get<double>());
      QCOMPARE(userValue(mp->residualTable(), r, 5), j["residuals"][r]["model_after"].get<double>());
    }
    QCOMPARE(fileBytes(folder + "/session.json"), manifest);
    // Apply: one undoable edit that sets the calibrated rig.
    QVERIFY(mp->applyButton()->isEnabled());
    const RigSpec before = doc.session().rig;
    QVERIFY(mp->applyToRig());
    QVERIFY(doc.isModified());
    QCOMPARE(doc.undoStack()->count(), 1);
    QCOMPARE(doc.undoStack()->undoText(), QString("Calibrate model"));
    QVERIFY(mp->result());  // still shown: the applied result
    QVERIFY(doc.session().rig.legs[0].joints.hullKr);
    QCOMPARE(*doc.session().rig.legs[0].joints.hullKr, *mp->result()->calibratedRig.legs[0].joints.hullKr);
    doc.undoStack()->undo();
    QCOMPARE(doc.session().rig.legs[0].joints.hullKr.has_value(), before.legs[0].joints.hullKr.has_value());
    QVERIFY(!mp->result());  // the rig changed: the results were for another rig
    QCOMPARE(fileBytes(folder + "/session.json"), manifest);
  }
};

QTEST_MAIN(CalibrationPageTest)
#include "calibration_page_test.moc"
