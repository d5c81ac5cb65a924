// The Identification page under the offscreen platform (Qt Test), on the demo campaign
// session: a short run fills the live plots and the results table with exactly the numbers
// of an independent call of the core on the same record and settings; a run at the study's
// budget cancels within a second with the GUI thread never blocked; the live plots cost
// the search less than 5% (posting on the worker, drawing on the GUI thread); records identified
// two at a time give the serial run's table; a session without an identification block cannot start.
#include <QApplication>
#include <QElapsedTimer>
#include <QComboBox>
#include <QLabel>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <ctime>

#include "acquisition/substructure/session_identification.h"
#include "app/gui/background_job.h"
#include "app/gui/identification_page.h"
#include "app/gui/plot_widget.h"
#include "app/gui/session_document.h"
#include "app/plot/plot_style.h"
#include "app/plot/render.h"
#include "core/session/session.h"
#include "pixel_stats.h"

using spud::gui::IdentificationPage;
using spud::gui::IdentificationSettings;
using spud::gui::SessionDocument;

class IdentificationPageTest : public QObject {
  Q_OBJECT
 private:
  QString demo() const { return QString(SPUDLAB_RESOURCE_DIR) + "/sessions/demo"; }

  static double threadCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }

  // A short single-threaded run of `records` in one domain (the frequency domain unless `time`).
  static IdentificationSettings shortRun(std::vector<std::string> records, int runs, int generations, bool time = false) {
    IdentificationSettings s;
    s.time = time;
    s.frequency = !time;
    s.records = std::move(records);
    s.runs = runs;
    s.generations = generations;
    s.jobs = 1;
    return s;
  }

  static void expectDrawn(spud::gui::PlotWidget* w, const char* what) {
    QVERIFY2(w->figure() != nullptr, what);
    const QImage img = spud::plot::renderImage(*w->figure(), QSize(800, 400));
    QCOMPARE(img.size(), QSize(800, 400));
    QVERIFY2(spud::test::nonWhitePixels(img) > 4000, what);                  // axes, labels, curves
    QVERIFY2(spud::test::pixelsNear(img, spud::plot::seriesColour(0)) > 150, what);  // the first curve
  }

 private slots:
  void shortRunFillsPlotsAndTableWithTheCoresNumbers() {
    SessionDocument doc;
    doc.open(demo());
    IdentificationPage page(&doc);
    page.resize(1200, 800);
    page.show();
    QCOMPARE(page.findChild<QListWidget*>("identificationRecords")->count(), 10);
    IdentificationSettings s = shortRun({"F2"}, 2, 12);
    s.seed = 7;
    page.setSettings(s);
    QCOMPARE(page.settings().records, std::vector<std::string>{"F2"});
    QSignalSpy ended(&page, &IdentificationPage::runEnded);
    QVERIFY(page.start());
    QVERIFY(!page.start());  // one run at a time
    QVERIFY(ended.wait(60000));
    QCOMPARE(ended.takeFirst().at(0).toBool(), true);
    QCOMPARE(page.generationsReceived(), 24L);
    QCOMPARE(page.resultsTable()->rowCount(), 1);
    QCOMPARE(page.resultsTable()->item(0, 0)->text(), QString("F2"));
    QCOMPARE(page.resultsTable()->item(0, 1)->text(), QString("frequency"));
    expectDrawn(page.fitnessPlot(), "fitness");
    expectDrawn(page.parameterPlot(), "parameters");
    expectDrawn(page.overlayPlot(), "overlay");
    QVERIFY2(page.summaryText().contains("frequency domain"), qPrintable(page.summaryText()));

    // The same record, settings and seed straight through the core.
    const spud::acq::SessionIdentification setup(spud::readSession(demo().toStdString()));
    spud::ident::IdentifyOptions opt = setup.options(spud::ident::Domain::Frequency);
    opt.ga.runs = 2, opt.ga.generations = 12, opt.ga.seed = 7, opt.ga.threads = 1;
    const auto direct = spud::ident::identifyRecord(setup.model(), setup.load(setup.recordIndices({"F2"})[0]).record,
                                                    setup.start(), setup.unknowns(), opt);
    const auto& shown = page.results().at(0);
    QCOMPARE(shown.result.parameters.supportKr, direct.parameters.supportKr);
    QCOMPARE(shown.result.parameters.alpha, direct.parameters.alpha);
    QCOMPARE(shown.result.evaluations, direct.evaluations);
    QCOMPARE(page.resultsTable()->item(0, 2)->text(), QString::number(direct.parameters.supportKr, 'f', 1));
    QCOMPARE(shown.reference, 550.0);  // the demo rig's static support_kr
  }

  // Three records two at a time give the serial run's table, row for row, and every
  // generation reaches the page (the plots follow one record's whole history at a time).
  void recordsIdentifiedTwoAtATimeGiveTheSerialResultsInOrder() {
    SessionDocument doc;
    doc.open(demo());
    auto identified = [&](int jobs) {
      IdentificationPage page(&doc);
      IdentificationSettings s = shortRun({"F1", "F2", "F3"}, 2, 6);
      s.time = true;  // both domains: six identifications
      s.jobs = jobs;
      page.setSettings(s);
      QSignalSpy ended(&page, &IdentificationPage::runEnded);
      QElapsedTimer clock;
      clock.start();
      if (!page.start() || !ended.wait(120000) || !ended.takeFirst().at(0).toBool()) return std::vector<std::pair<QString, double>>{};
      qInfo("%d record(s) at a time: %.2f s", jobs, clock.elapsed() / 1000.0);
      const long expected = 6L * 2 * 6;
      if (page.generationsReceived() != expected) qWarning("%ld generations received, %ld expected", page.generationsReceived(), expected);
      std::vector<std::pair<QString, double>> rows;
      for (int r = 0; r < page.resultsTable()->rowCount(); ++r)
        rows.emplace_back(page.resultsTable()->item(r, 0)->text() + " " + page.resultsTable()->item(r, 1)->text(),
                          page.results().at(static_cast<size_t>(r)).result.parameters.supportKr);
      if (page.generationsReceived() != expected) rows.clear();
      return rows;
    };
    const auto serial = identified(1), parallel = identified(2);
    QCOMPARE(serial.size(), size_t(6));
    QCOMPARE(serial.front().first, QString("F1 time"));
    QCOMPARE(serial.back().first, QString("F3 frequency"));
    QCOMPARE(parallel.size(), serial.size());
    for (size_t r = 0; r < serial.size(); ++r) {
      QCOMPARE(parallel[r].first, serial[r].first);
      QCOMPARE(parallel[r].second, serial[r].second);  // bit for bit: a record's search is the same on any thread
    }
  }

  void theOptimizerChoiceReachesTheCore() {
    SessionDocument doc;
    doc.open(demo());
    IdentificationPage page(&doc);
    auto* combo = page.findChild<QComboBox*>("identificationOptimizer");
    QVERIFY(combo != nullptr);
    QCOMPARE(combo->count(), 3);
    QCOMPARE(page.settings().optimizer, spud::ident::Optimizer::Ssrm);  // the thesis's method by default
    IdentificationSettings s = shortRun({"F2"}, 1, 20);
    s.optimizer = spud::ident::Optimizer::Cmaes;
    page.setSettings(s);
    QCOMPARE(combo->currentData().toString(), QString("cmaes"));
    QCOMPARE(page.settings().optimizer, spud::ident::Optimizer::Cmaes);
    QSignalSpy ended(&page, &IdentificationPage::runEnded);
    QVERIFY(page.start());
    QVERIFY(ended.wait(60000));
    QCOMPARE(ended.takeFirst().at(0).toBool(), true);
    const spud::acq::SessionIdentification setup(spud::readSession(demo().toStdString()));
    spud::ident::IdentifyOptions opt = setup.options(spud::ident::Domain::Frequency);
    opt.optimizer = spud::ident::Optimizer::Cmaes;
    opt.ga.runs = 1, opt.ga.generations = 20, opt.ga.seed = 1, opt.ga.threads = 1;
    const auto direct = spud::ident::identifyRecord(setup.model(), setup.load(setup.recordIndices({"F2"})[0]).record,
                                                    setup.start(), setup.unknowns(), opt);
    QCOMPARE(page.results().at(0).result.parameters.supportKr, direct.parameters.supportKr);
    QCOMPARE(page.results().at(0).result.evaluations, direct.evaluations);
    QCOMPARE(page.generationsReceived(), direct.evaluations / 30 - 1);  // one report per generation after the first population
  }

  void pooledRecordsAndTheQuietWindowReachTheCore() {
    SessionDocument doc;
    doc.open(demo());
    IdentificationPage page(&doc);
    // The quiet window is an undoable session edit; the demo has [2.624, 5.0].
    auto* begin = page.findChild<QDoubleSpinBox*>("quietWindowBegin");
    QVERIFY(begin != nullptr);
    QCOMPARE(begin->value(), 2.624);
    QVERIFY(page.setNoiseWindow(2.7, 4.9));
    QCOMPARE(doc.session().identification->noiseBeginSeconds, 2.7);
    QCOMPARE(doc.session().identification->noiseEndSeconds, 4.9);
    QCOMPARE(begin->value(), 2.7);  // the page follows the edit
    QVERIFY(page.setNoiseWindow(3.0, 3.0));  // the same begin and end: none
    QVERIFY(!doc.session().identification->hasNoiseWindow());
    doc.undoStack()->undo();
    QCOMPARE(doc.session().identification->noiseEndSeconds, 4.9);

    IdentificationSettings s = shortRun({"F1", "F3"}, 1, 8);
    s.pool = true;
    page.setSettings(s);
    QVERIFY(page.findChild<QCheckBox*>("identificationPool")->isChecked());
    QSignalSpy ended(&page, &IdentificationPage::runEnded);
    QVERIFY(page.start());
    QVERIFY(ended.wait(60000));
    QCOMPARE(ended.takeFirst().at(0).toBool(), true);
    QCOMPARE(page.resultsTable()->rowCount(), 1);
    QCOMPARE(page.resultsTable()->item(0, 0)->text(), QString("F1+F3"));
    // The same fit straight through the core, on the edited session.
    const spud::acq::SessionIdentification setup(doc.session());
    spud::ident::IdentifyOptions opt = setup.options(spud::ident::Domain::Frequency);
    QCOMPARE(opt.objective.noiseBeginSeconds, 2.7);
    opt.ga.runs = 1, opt.ga.generations = 8, opt.ga.seed = 1, opt.ga.threads = 1;
    const auto f1 = setup.load(setup.recordIndices({"F1"})[0]), f3 = setup.load(setup.recordIndices({"F3"})[0]);
    const auto direct = spud::ident::identifyRecords(setup.model(), {&f1.record, &f3.record}, setup.start(), setup.unknowns(), opt);
    QCOMPARE(page.results().at(0).result.parameters.supportKr, direct.parameters.supportKr);
  }

  void keptResultsStartTheDamagedStatesSearchAndGiveTheDamage() {
    SessionDocument doc;
    doc.open(demo());
    IdentificationPage page(&doc);
    QVERIFY(!page.keepAsUndamaged());  // nothing to keep yet
    page.setSettings(shortRun({"F1", "F2"}, 1, 6));
    QSignalSpy ended(&page, &IdentificationPage::runEnded);
    QVERIFY(page.start());
    QVERIFY(ended.wait(60000));
    QVERIFY(page.keepAsUndamaged());
    const double ku = (page.results().at(0).result.parameters.supportKr + page.results().at(1).result.parameters.supportKr) / 2;
    const spud::ident::SubstructureParameters kept = page.settings().undamaged.at("frequency");
    QCOMPARE(kept.supportKr, ku);
    QVERIFY(page.findChild<QLabel*>("undamagedState")->text().contains("frequency"));
    // The "damaged" state here is the same session: the search starts from the kept mean.
    QVERIFY(page.start());
    QVERIFY(ended.wait(60000));
    QVERIFY2(page.summaryText().contains("damage (eq. 3.7)"), qPrintable(page.summaryText()));
    const spud::acq::SessionIdentification setup(spud::readSession(demo().toStdString()));
    spud::ident::IdentifyOptions opt = setup.options(spud::ident::Domain::Frequency);
    opt.ga.runs = 1, opt.ga.generations = 6, opt.ga.seed = 1, opt.ga.threads = 1;
    opt.startFrom = {kept};
    const auto direct = spud::ident::identifyRecord(setup.model(), setup.load(setup.recordIndices({"F1"})[0]).record, setup.start(),
                                                    setup.unknowns(), opt);
    QCOMPARE(page.results().at(0).result.parameters.supportKr, direct.parameters.supportKr);
    const auto d = spud::ident::damageIndex({page.results().at(0).result.parameters.supportKr, page.results().at(1).result.parameters.supportKr}, ku);
    QVERIFY2(page.summaryText().contains(QString::number(100 * d.mean, 'f', 2)), qPrintable(page.summaryText()));
    page.forgetUndamaged();
    QVERIFY(page.settings().undamaged.empty());
    QVERIFY(!page.summaryText().contains("damage"));
  }

  void studyBudgetRunCancelsWithinASecondAndNeverBlocksTheGui() {
    SessionDocument doc;
    doc.open(demo());
    IdentificationPage page(&doc);
    page.show();
    IdentificationSettings s;  // the study's budget: 15 runs x 100 generations, both domains, 10 records
    s.jobs = 2;
    page.setSettings(s);
    QSignalSpy ended(&page, &IdentificationPage::runEnded);
    QVERIFY(page.start());
    QTRY_VERIFY_WITH_TIMEOUT(page.generationsReceived() >= 40 && page.overlayPlot()->figure(), 30000);
    expectDrawn(page.fitnessPlot(), "live fitness");
    expectDrawn(page.overlayPlot(), "live overlay");
    // The GUI thread's own clock while the search runs and the plots redraw: a 20 ms timer
    // whose gaps show any block of the event loop.
    QElapsedTimer sinceTick;
    qint64 longestGapMs = 0;
    int ticks = 0;
    QTimer tick;
    tick.setInterval(20);
    connect(&tick, &QTimer::timeout, [&] {
      if (sinceTick.isValid()) longestGapMs = std::max(longestGapMs, sinceTick.elapsed());
      sinceTick.restart();
      ++ticks;
    });
    const long before = page.generationsReceived();
    tick.start();
    QTest::qWait(1000);
    tick.stop();
    qInfo("GUI thread during the search: %d ticks of 20 ms in 1 s, longest gap %lld ms; %ld generations drawn meanwhile",
          ticks, longestGapMs, page.generationsReceived() - before);
    QVERIFY2(ticks >= 10, qPrintable(QString::number(ticks)));  // the window can repaint at >= 10 Hz
    QVERIFY2(longestGapMs < 250, qPrintable(QString::number(longestGapMs)));
    QVERIFY(page.generationsReceived() > before);
    QVERIFY(page.running());
    QElapsedTimer c;
    c.start();
    page.cancel();
    QVERIFY(ended.wait(5000));
    const qint64 cancelMs = c.elapsed();
    qInfo("cancel took %lld ms", cancelMs);
    QVERIFY2(cancelMs < 1000, qPrintable(QString::number(cancelMs)));
    QCOMPARE(ended.takeFirst().at(0).toBool(), false);
    QVERIFY2(page.statusText().contains("Cancelled"), qPrintable(page.statusText()));
    QVERIFY(page.start());  // a new run can start at once
    page.cancel();
    QVERIFY(ended.wait(5000));
  }

  void liveProgressCostsTheSearchLessThanFivePercent() {
    SessionDocument doc;
    doc.open(demo());
    IdentificationPage page(&doc);
    page.resize(1200, 800);
    page.show();  // the plots are painted as in the window
    page.setSettings(shortRun({"F1", "F3"}, 3, 40, true));
    QSignalSpy ended(&page, &IdentificationPage::runEnded);
    QTest::qWait(300);  // the first paint of the page is not the run's
    const double guiCpuBefore = threadCpuSeconds();
    QVERIFY(page.start());
    QVERIFY(ended.wait(120000));
    const double guiCpu = threadCpuSeconds() - guiCpuBefore;  // this thread: polls, figures, painting
    QCOMPARE(page.results().size(), size_t(2));
    const double search = page.results()[0].seconds + page.results()[1].seconds;
    qInfo("GUI thread: %.3f s of CPU for %.3f s of search (%.2f%%)", guiCpu, search, 100 * guiCpu / search);
    QVERIFY2(guiCpu < 0.05 * search, qPrintable(QString::number(guiCpu)));
    for (const auto& r : page.results()) {
      qInfo("%s: %.3f s, posting progress %.4f s (%.2f%%)", r.result.label.c_str(), r.seconds, r.progressSeconds,
            100 * r.progressSeconds / r.seconds);
      QVERIFY(r.progressSeconds > 0.0);
      QVERIFY2(r.progressSeconds < 0.05 * r.seconds, r.result.label.c_str());
    }
  }

  void unknownsAndBandAreUndoableSessionEditsThatTheRunUses() {
    SessionDocument doc;
    doc.open(demo());
    IdentificationPage page(&doc);
    const auto original = doc.session().identification->unknowns;
    QCOMPARE(original.size(), size_t(3));
    // Hold alpha at the rig's value: a session edit, undoable, used by the next run.
    QVERIFY(page.setUnknown("alpha", false, 0, 0));
    QCOMPARE(doc.session().identification->unknowns.size(), size_t(2));
    QVERIFY(doc.isModified());
    QVERIFY(page.setBand(210.0, 480.0));
    QCOMPARE(doc.session().identification->bandLowHz, 210.0);
    // Refused edits name the field and change nothing.
    QVERIFY(!page.setUnknown("support_kr", true, 900.0, 300.0));
    QVERIFY2(page.statusText().contains("support_kr"), qPrintable(page.statusText()));
    QVERIFY(!page.setBand(300.0, 250.0));
    QVERIFY2(page.statusText().contains("identification.band_hz"), qPrintable(page.statusText()));
    QCOMPARE(doc.session().identification->bandHighHz, 480.0);

    page.setSettings(shortRun({"F1"}, 1, 5));
    QSignalSpy ended(&page, &IdentificationPage::runEnded);
    QVERIFY(page.start());
    QVERIFY(ended.wait(60000));
    QCOMPARE(page.results().size(), size_t(1));
    QCOMPARE(page.results()[0].result.parameters.alpha, doc.session().rig.damping.alpha);  // held, not searched

    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.session().identification->unknowns.size(), original.size());
    QCOMPARE(doc.session().identification->bandLowHz, 200.0);
    QVERIFY(!doc.isModified());
    auto* table = page.findChild<QTableWidget*>("identificationUnknowns");
    QCOMPARE(table->item(1, 0)->checkState(), Qt::Checked);  // the page follows the undo
  }

  void sessionWithoutIdentificationBlockCannotStart() {
    SessionDocument doc;
    doc.newFromTemplate("lab-1to210");
    IdentificationPage page(&doc);
    auto* run = page.findChild<QPushButton*>("runIdentification");
    QVERIFY(run && !run->isEnabled());
    QVERIFY2(page.statusText().contains("identification block") || page.statusText().contains("no shaker records"),
             qPrintable(page.statusText()));
    // start() anyway (a shortcut): the core's message, no crash.
    IdentificationSettings s;
    page.setSettings(s);
    QVERIFY(!page.start() || QSignalSpy(&page, &IdentificationPage::runEnded).wait(10000));
  }
};

QTEST_MAIN(IdentificationPageTest)
#include "identification_page_test.moc"
