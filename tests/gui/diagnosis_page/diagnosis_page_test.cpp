// The diagnosis page on the demo session (Qt Test, offscreen): a small diagnosis (two
// effects, two folds) runs in the background with progress, its verdict label says what
// `spudlab-cli diagnose --json` says for the same options, the tables hold the stages and
// candidates, the gap map is drawn; a run cancelled early ends within two seconds.
#include <QApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>
#include <cmath>

#include <nlohmann/json.hpp>

#include "app/gui/background_job.h"
#include "app/gui/diagnosis_page.h"
#include "app/gui/diagnosis_tables.h"
#include "app/gui/plot_widget.h"
#include "app/gui/session_document.h"
#include "app/plot/bar_chart.h"
#include "app/plot/heat_map.h"
#include "app/plot/render.h"
#include "pixel_stats.h"
#include "support/sanitizer_slowdown.h"
#include "support/cli_run.h"

using namespace spud;
using gui::DiagnosisPage;
using gui::SessionDocument;

namespace {

QString demoFolder() { return QString(SPUDLAB_RESOURCE_DIR) + "/sessions/demo"; }

bool relClose(double a, double b, double tol) { return std::abs(a - b) <= tol * std::max(std::abs(a), std::abs(b)); }

}  // namespace

class DiagnosisPageTest : public QObject {
  Q_OBJECT
 private slots:
  void smallDiagnosisShowsTheVerdictOfTheCli() {
    SessionDocument doc;
    doc.open(demoFolder());
    DiagnosisPage page(&doc);
    page.setEffects({"leg_hull_joint", "sensor_mass"});
    QCOMPARE(page.checkedEffects(), QStringList({"leg_hull_joint", "sensor_mass"}));
    page.setFolds(2);
    page.setJobs(2);
    QSignalSpy finished(&page, &DiagnosisPage::finished);
    QSignalSpy progress(page.job(), &gui::BackgroundJob::progress);
    QElapsedTimer t;
    t.start();
    QVERIFY(page.start());
    QVERIFY(page.running());
    QVERIFY(!page.runButton()->isEnabled());
    QVERIFY(page.cancelButton()->isEnabled());
    QVERIFY(!page.start());  // one at a time
    QVERIFY(finished.wait(120000 * test::kSanitizerSlowdown));
    qInfo("diagnosis in the page: %.1f s", t.elapsed() / 1000.0);
    QVERIFY2(finished.takeFirst().at(0).toBool(), qPrintable(page.statusText()));
    QVERIFY(progress.count() >= 3);
    QCOMPARE(page.progressBar()->value(), page.progressBar()->maximum());
    QVERIFY(page.runButton()->isEnabled());
    QVERIFY(page.report());

    // The CLI on the same session and options (its default --jobs 1: results do not depend on it).
    const test::CliRun cli =
        test::runCli("diagnose " + demoFolder().toStdString() + " --effects leg_hull_joint,sensor_mass --folds 2 --json");
    QCOMPARE(cli.rc, 0);
    const auto j = nlohmann::json::parse(cli.out);
    const std::string effect = j["verdict"]["effect"].get<std::string>();
    QCOMPARE(effect, std::string("leg_hull_joint"));  // the demo's hidden effect
    QCOMPARE(page.report()->verdict.effect, effect);
    QCOMPARE(page.verdictLabel()->text(), QString::fromStdString(j["verdict"]["sentence"].get<std::string>()));
    QVERIFY(page.verdictLabel()->text().contains(QString::fromStdString(effect)));
    QVERIFY(page.verdictLabel()->font().pointSizeF() > QApplication::font().pointSizeF());

    // Stage summary: one row per stage of the JSON, gap and z as the core computed them.
    QTableWidget* stages = page.stageTable();
    QCOMPARE(stages->rowCount(), static_cast<int>(j["baseline"]["stages"].size()));
    for (int r = 0; r < stages->rowCount(); ++r) {
      const auto& g = j["baseline"]["stages"][stages->item(r, 0)->text().toStdString()];
      if (g["measurements"].get<int>() == 0) continue;
      QVERIFY(relClose(stages->item(r, 2)->data(Qt::UserRole).toDouble(), g["gap"].get<double>(), 1e-9));
      QVERIFY(relClose(stages->item(r, 4)->data(Qt::UserRole).toDouble(), g["z"].get<double>(), 1e-9));
    }
    // Candidates, best first, then the effects that were not tested.
    QTableWidget* cands = page.candidateTable();
    QCOMPARE(cands->rowCount(), static_cast<int>(j["candidates"].size() + j["pairs"].size() + j["not_tested"].size()));
    for (int r = 0; r < static_cast<int>(j["candidates"].size()); ++r) {
      const auto& c = j["candidates"][r];
      QCOMPARE(cands->item(r, gui::kCandidateEffectColumn)->text(), QString::fromStdString(c["effect"].get<std::string>()));
      QVERIFY(relClose(cands->item(r, 6)->data(Qt::UserRole).toDouble(), c["heldout_shrink_pct"].get<double>(), 1e-9));
      QVERIFY(relClose(cands->item(r, 3)->data(Qt::UserRole).toDouble(), c["parameters"].begin().value().get<double>(), 1e-9));
      QVERIFY(relClose(cands->item(r, 10)->data(Qt::UserRole).toDouble(), c["support_kr_after"].get<double>(), 1e-9));
    }
    QCOMPARE(cands->item(0, 7)->text(), QString("yes"));

    // The gap map: the report's heat map, channel x band, drawn.
    QVERIFY(page.gapMap()->figure());
    const auto* map = dynamic_cast<const plot::HeatMap*>(page.gapMap()->figure().get());
    QVERIFY(map);
    QVERIFY(map->rows >= 2 && map->columns >= 10);
    const QImage img = plot::renderImage(*map, {900, 560});
    QVERIFY(test::nonWhitePixels(img) > 900 * 560 / 4);
    int coloured = 0;
    for (double v : {0.1, 0.5, 0.9}) coloured += test::pixelsNear(img, plot::viridis(v), 20);
    QVERIFY2(coloured > 2000, qPrintable(QString::number(coloured)));

    // Before / after: the top candidate's held-out gap per stage with and without it, as
    // the core computed them; selecting another candidate shows that one.
    const auto* ba = dynamic_cast<const plot::BarChart*>(page.beforeAfterPlot()->figure().get());
    QVERIFY(ba);
    const auto& top = page.report()->candidates.front();
    QCOMPARE(ba->categories.size(), top.stageZBefore.size());
    QCOMPARE(ba->groups.size(), size_t(2));
    for (size_t k = 0; k < ba->categories.size(); ++k) {
      const std::string stage = ba->categories[k].toStdString();
      QCOMPARE(ba->groups[0].values[k], std::max(top.stageZBefore.at(stage), 0.1));
      if (top.stageZAfter.count(stage)) QCOMPARE(ba->groups[1].values[k], std::max(top.stageZAfter.at(stage), 0.1));
    }
    QVERIFY(test::nonWhitePixels(plot::renderImage(*ba, {700, 420})) > 5000);
    cands->setCurrentCell(1, 0);
    QVERIFY(page.beforeAfterPlot()->figure().get() != ba);
  }

  // Pairs (tried when no single candidate closes the gap) follow the single candidates in
  // the table, each with both parameters; a row selects the hypothesis it shows.
  void pairsFollowTheSingleCandidates() {
    diag::DiagnosisReport r;
    diag::CandidateResult single;
    single.effect = "leg_hull_joint", single.parameter = "kr", single.unit = "N m/rad", single.value = 1e4;
    single.fittedOn = {"static", "impact"};
    single.heldoutShrinkPct = 66.7, single.significant = true;
    diag::CandidateResult pair = single;
    pair.also.push_back({"channel_skew", "CH5", "delay", "s", 2.5e-4, 1e-5});
    pair.heldoutShrinkPct = 100.0, pair.beatsSingle = true;
    r.candidates = {single};
    r.pairs = {pair};
    r.notTested = {{"support_friction", "non-linear"}};
    QTableWidget t(0, 0);
    gui::setupCandidateTable(&t);
    gui::fillCandidateTable(&t, r);
    QCOMPARE(t.rowCount(), 3);
    QCOMPARE(t.item(1, 0)->text(), QString("pair 1"));
    QCOMPARE(t.item(1, gui::kCandidateEffectColumn)->text(), QString("leg_hull_joint+channel_skew(CH5)"));
    QCOMPARE(t.item(1, 2)->text(), QString("kr; delay"));
    QCOMPARE(t.item(1, 3)->text(), QString("10000; 0.00025"));
    QCOMPARE(t.item(1, 5)->text(), QString("N m/rad; s"));
    QCOMPARE(t.item(2, gui::kCandidateEffectColumn)->text(), QString("support_friction"));
    QCOMPARE(gui::hypothesisAtRow(r, 1), &r.pairs.front());
    QCOMPARE(gui::hypothesisAtRow(r, 2), nullptr);
  }

  void cancelStopsTheDiagnosisWithinTwoSeconds() {
    SessionDocument doc;
    doc.open(demoFolder());
    DiagnosisPage page(&doc);  // every effect, five folds: minutes if it ran to the end
    QSignalSpy finished(&page, &DiagnosisPage::finished);
    QSignalSpy progress(page.job(), &gui::BackgroundJob::progress);
    QVERIFY(page.start());
    QVERIFY(progress.wait(20000 * test::kSanitizerSlowdown));  // reading the records
    QElapsedTimer t;
    t.start();
    page.cancel();
    QVERIFY(finished.wait(5000 * test::kSanitizerSlowdown));
    const qint64 ms = t.elapsed();
    qInfo("cancelled after %lld ms", static_cast<long long>(ms));
    QVERIFY2(ms < 2000 * test::kSanitizerSlowdown, qPrintable(QString::number(ms)));  // 2 s: the claim
    QCOMPARE(finished.takeFirst().at(0).toBool(), false);
    QVERIFY(!page.running());
    QVERIFY2(page.statusText().contains("Cancelled"), qPrintable(page.statusText()));
    QVERIFY(!page.report());
    QVERIFY(page.runButton()->isEnabled());

    // Cancelled later, in the baseline's fits, and the page destroyed while it runs.
    auto* later = new DiagnosisPage(&doc);
    QSignalSpy laterProgress(later->job(), &gui::BackgroundJob::progress);
    QVERIFY(later->start());
    QTRY_VERIFY_WITH_TIMEOUT(!laterProgress.isEmpty() && laterProgress.last().at(1).toString().startsWith("baseline"), 60000 * test::kSanitizerSlowdown);
    t.restart();
    delete later;
    qInfo("destroyed while running after %lld ms", static_cast<long long>(t.elapsed()));
    QVERIFY(t.elapsed() < 2000 * test::kSanitizerSlowdown);
  }
};

QTEST_MAIN(DiagnosisPageTest)
#include "diagnosis_page_test.moc"
