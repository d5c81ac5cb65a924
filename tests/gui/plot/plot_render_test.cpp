// spudlab_plot rendered offscreen: every plot kind drawn into a QImage is not blank, has
// the requested size, carries pixels of its curves / bars / cells and dark label pixels
// in the axis margins; PDFs are valid; min/max decimation keeps every extreme.
#include <gtest/gtest.h>

#include <QFile>
#include <QGuiApplication>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <unistd.h>

#include "acquisition/excitation/excitation_generator.h"
#include "acquisition/excitation/wav_file.h"
#include "acquisition/scope/scope_import.h"
#include "app/plot/axis.h"
#include "app/plot/bar_chart.h"
#include "app/plot/decimate.h"
#include "app/plot/excitation_figure.h"
#include "app/plot/frf_figure.h"
#include "app/plot/heat_map.h"
#include "app/plot/line_plot.h"
#include "app/plot/plot_style.h"
#include "app/plot/render.h"
#include "app/plot/rig_figure.h"
#include "app/plot/scope_figure.h"
#include "core/model/builtin_rigs.h"
#include "core/util/error.h"
#include "core/session/session.h"
#include "pixel_stats.h"
#include "support/expect_close.h"

namespace {

namespace fs = std::filesystem;
using namespace spud;
using namespace spud::plot;

// Fonts need a QGuiApplication (offscreen platform, set by CTest).
void ensureApp() {
  if (QGuiApplication::instance()) return;
  static int argc = 1;
  static char name[] = "gui_plot_test";
  static char* argv[] = {name, nullptr};
  static QGuiApplication app(argc, argv);
}

class PlotRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { ensureApp(); }
};

Session defaultSession() { return readSession(test::resourcePath("sessions/default")); }

void expectNotBlank(const QImage& img, QSize size, double minInkFraction = 0.01) {
  ASSERT_FALSE(img.isNull());
  EXPECT_EQ(img.size(), size);
  const int ink = test::nonWhitePixels(img);
  EXPECT_GT(ink, minInkFraction * size.width() * size.height()) << "image nearly blank";
  EXPECT_LT(ink, 0.9 * size.width() * size.height()) << "image nearly all ink";
}

std::shared_ptr<LinePlot> sinePlot(std::size_t n) {
  auto p = std::make_shared<LinePlot>();
  p->title = "100k-point sine";
  p->x = {"time (s)", false, {}, {}};
  p->y = {"signal (V)", false, {}, {}};
  Series s;
  s.name = "sine";
  for (std::size_t i = 0; i < n; ++i) {
    s.x.push_back(i * 1e-4);
    s.y.push_back(std::sin(2 * std::numbers::pi * 5 * i * 1e-4));
  }
  p->series.push_back(std::move(s));
  return p;
}

TEST(Decimation, HundredThousandPointsBecomeFourPerColumnAndKeepExtremes) {
  const std::size_t n = 100000;
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) y[i] = std::sin(i * 0.01);
  y[54321] = 7.0;  // one spike must survive
  const auto runs = decimateMinMax(n, [&](std::size_t i) { return 800.0 * i / n; }, [&](std::size_t i) { return y[i]; });
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_LE(runs[0].size(), 4 * 801);
  double top = -1e9;
  for (const QPointF& q : runs[0]) top = std::max(top, q.y());
  EXPECT_EQ(top, 7.0);
}

TEST(Decimation, NonFinitePointsBreakTheCurve) {
  std::vector<double> y{1, 2, NAN, 3, 4};
  const auto runs = decimateMinMax(5, [](std::size_t i) { return double(i); }, [&](std::size_t i) { return y[i]; });
  EXPECT_EQ(runs.size(), 2u);
}

TEST(Axis, LogTicksLabelDecadesAndLinearTicksAreNice) {
  const auto t = logTicks(1, 1000, 8);
  QStringList labels;
  for (const Tick& k : t)
    if (!k.label.isEmpty()) labels << k.label;
  EXPECT_EQ(labels, QStringList({"1", "10", "100", "1000"}));
  const auto l = linearTicks(0, 1, 5);
  ASSERT_GE(l.size(), 3u);
  EXPECT_EQ(l.front().label, "0");
  EXPECT_EQ(l.back().label, "1");
  EXPECT_EQ(tickLabel(0.05, 0.05), "0.05");
  const AxisMap m(1, 100, 0, 200, true);
  EXPECT_NEAR(m(10), 100, 1e-9);
  EXPECT_NEAR(m.inverse(100), 10, 1e-9);
}

TEST_F(PlotRender, LinePlotOf100kPointsHasCurveAndLabelPixels) {
  const QSize size(900, 560);
  const QImage img = renderImage(*sinePlot(100000), size);
  expectNotBlank(img, size);
  EXPECT_GT(test::pixelsNear(img, seriesColour(0)), 2000);
  // Tick labels and the y label left of the plot, x label at the bottom.
  EXPECT_GT(test::darkPixels(img, QRect(0, 60, 70, 400)), 100);
  EXPECT_GT(test::darkPixels(img, QRect(300, 520, 300, 40)), 30);
}

TEST_F(PlotRender, HighDpiImageHasTwiceThePixels) {
  const QImage img = renderImage(*sinePlot(1000), QSize(400, 300), 2.0);
  EXPECT_EQ(img.size(), QSize(800, 600));
  EXPECT_GT(test::pixelsNear(img, seriesColour(0)), 1000);
}

TEST_F(PlotRender, LogLogPlotDrawsPowerLawAndWarningHighlights) {
  auto p = std::make_shared<LinePlot>();
  p->x = {"frequency (Hz)", true, {}, {}};
  p->y = {"|H|", true, {}, {}};
  Series s;
  s.name = "1/f²";
  for (int i = 0; i < 500; ++i) {
    const double f = std::pow(10.0, -1 + 4.0 * i / 499);
    s.x.push_back(f);
    s.y.push_back(1 / (f * f));
  }
  s.highlight = {10, 200, 400};
  p->series.push_back(s);
  p->spans.push_back({10, 100, "band"});
  const QSize size(700, 450);
  const QImage img = renderImage(*p, size);
  expectNotBlank(img, size);
  EXPECT_GT(test::pixelsNear(img, seriesColour(0)), 500);
  EXPECT_GT(test::pixelsNear(img, warningColour(), 50), 20);
}

TEST_F(PlotRender, HeatMapHasCellsAndColourBar) {
  HeatMap h;
  h.title = "gap map";
  h.xLabel = "band";
  h.yLabel = "channel";
  h.colourLabel = "gap (dB)";
  h.rows = 6;
  h.columns = 10;
  for (int r = 0; r < h.rows; ++r) {
    h.rowLabels.push_back(QString("CH%1").arg(r + 1));
    for (int c = 0; c < h.columns; ++c) h.values.push_back(r * 10 + c);
  }
  for (int c = 0; c < h.columns; ++c) h.columnLabels.push_back(QString::number(200 + 30 * c));
  const QSize size(800, 500);
  const QImage img = renderImage(h, size);
  expectNotBlank(img, size, 0.3);
  EXPECT_GT(test::pixelsNear(img, viridis(0.0), 12), 1000);
  EXPECT_GT(test::pixelsNear(img, viridis(1.0), 12), 1000);
  // The colour bar lies right of the cells.
  EXPECT_GT(test::pixelsNear(img, viridis(1.0), 12, QRect(size.width() - 120, 0, 120, size.height())), 50);
}

TEST_F(PlotRender, BarChartHasBarsOfEachGroup) {
  BarChart b;
  b.title = "natural frequencies";
  b.xLabel = "mode";
  b.y.label = "frequency (Hz)";
  b.categories = {"1", "2", "3", "4"};
  b.groups = {{"model", {10, 40, 90, 160}, {}}, {"measured", {11, 38, 95, 150}, {}}};
  const QSize size(600, 400);
  const QImage img = renderImage(b, size);
  expectNotBlank(img, size);
  EXPECT_GT(test::pixelsNear(img, seriesColour(0), 10), 2000);
  EXPECT_GT(test::pixelsNear(img, seriesColour(1), 10), 2000);
}

TEST_F(PlotRender, RigDrawingOfTheDefaultSessionShowsLegsSensorsAndHull) {
  const FigurePtr fig = makeRigFigure(defaultSession());
  const QSize size = fig->preferredSize();
  const QImage img = renderImage(*fig, size);
  expectNotBlank(img, size);
  EXPECT_GT(test::pixelsNear(img, seriesColour(0), 20), 300);  // leg FW
  EXPECT_GT(test::pixelsNear(img, seriesColour(1), 20), 300);  // leg AF (+ force sensor)
  EXPECT_GT(test::pixelsNear(img, QColor(190, 200, 215), 6), 200);  // hull
  EXPECT_GT(test::pixelsNear(img, warningColour(), 40), 20);  // interface line
}

TEST_F(PlotRender, RigDrawingOfThePrototypeBeamHull) {
  Session s = builtinSession("prototype-franklin");
  s.channels.clear();
  s.identification.reset();
  const FigurePtr fig = makeRigFigure(s);
  const QSize size(500, 600);
  const QImage img = renderImage(*fig, size);
  expectNotBlank(img, size);
  EXPECT_GT(test::pixelsNear(img, seriesColour(0), 20), 200);
}

TEST_F(PlotRender, ModesFigureDrawsFourDeformedShapes) {
  const FigurePtr fig = makeModesFigure(defaultSession(), 4);
  const QSize size = fig->preferredSize();
  const QImage img = renderImage(*fig, size);
  expectNotBlank(img, size);
  // Each quarter holds a deformed leg.
  for (int k = 0; k < 4; ++k)
    EXPECT_GT(test::pixelsNear(img, seriesColour(0), 20, QRect(k * size.width() / 4, 0, size.width() / 4, size.height())), 100)
        << "mode " << k + 1;
}

TEST_F(PlotRender, FrfFigureHasOneCurvePerAccelerationOutputOnLogAxes) {
  const auto fig = makeFrfFigure(defaultSession());
  EXPECT_TRUE(fig->x.log);
  EXPECT_TRUE(fig->y.log);
  EXPECT_EQ(fig->series.size(), 5u);  // CH2, CH3, CH5, CH6, CH7 (hull a_x)
  for (const Series& s : fig->series)
    for (double v : s.y) ASSERT_TRUE(std::isfinite(v) && v > 0);
  const QSize size(900, 560);
  const QImage img = renderImage(*fig, size);
  expectNotBlank(img, size);
  for (int k = 0; k < 5; ++k) EXPECT_GT(test::pixelsNear(img, seriesColour(k), 25), 150) << "curve " << k;
}

TEST_F(PlotRender, ExcitationPreviewFromSamplesAndFromWav) {
  acq::ExcitationOptions o;
  o.band = acq::Band{200, 500};
  o.samples = 2048;
  const acq::Excitation ex = acq::generateExcitation(o, 1);
  ExcitationPreview e;
  e.samples = ex.samples;
  e.rateHz = o.sampleRateHz;
  e.psd = previewPsd(ex.samples, e.rateHz);
  e.bandHz = std::make_pair(200.0, 500.0);
  ASSERT_GT(e.psd.frequency.size(), 10);
  const auto fig = makeExcitationFigure(e);
  EXPECT_EQ(fig->cells.size(), 2u);
  const QSize size = fig->preferredSize();
  const QImage img = renderImage(*fig, size);
  expectNotBlank(img, size);
  EXPECT_GT(test::pixelsNear(img, seriesColour(0), 25, QRect(0, 0, size.width(), size.height() / 2)), 1000);
  EXPECT_GT(test::pixelsNear(img, seriesColour(0), 25, QRect(0, size.height() / 2, size.width(), size.height() / 2)), 300);

  const fs::path dir = fs::temp_directory_path() / ("spudlab-plot-test-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  acq::writeWav(dir / "drive.wav", ex.samples, 2000, acq::SampleFormat::Pcm24, true);
  const auto wavFig = makeExcitationFigure(dir / "drive.wav");
  EXPECT_TRUE(wavFig->title.contains("drive.wav"));
  expectNotBlank(renderImage(*wavFig, size), size);
  fs::remove_all(dir);
}

TEST_F(PlotRender, ScopeFigureHighlightsClippedSamples) {
  const acq::ScopeRecord rec = acq::importScopeCsv(test::testDataPath("scope/keysight-overflow-markers.csv"));
  const auto fig = makeScopeFigure(rec);
  ASSERT_EQ(fig->cells.size(), rec.channels.size());
  std::size_t highlighted = 0;
  for (const auto& c : rec.channels) highlighted += clippedIndices(c, {}).size();
  EXPECT_GT(highlighted, 0u);
  const QSize size = fig->preferredSize();
  const QImage img = renderImage(*fig, size);
  expectNotBlank(img, size);
  EXPECT_GT(test::pixelsNear(img, warningColour(), 50), 30);  // markers and the note
}

TEST_F(PlotRender, PdfIsWrittenAndStartsWithPdfHeader) {
  const fs::path f = fs::temp_directory_path() / ("spudlab-plot-" + std::to_string(::getpid()) + ".pdf");
  savePdf(*sinePlot(100000), f, QSize(900, 560), "test");
  QFile file(QString::fromStdString(f.string()));
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QByteArray bytes = file.readAll();
  EXPECT_TRUE(bytes.startsWith("%PDF-"));
  EXPECT_TRUE(bytes.trimmed().endsWith("%%EOF"));
  EXPECT_GT(bytes.size(), 2000);
  fs::remove(f);
  EXPECT_THROW(saveFigure(*sinePlot(10), "/nonexistent-dir/x.png"), spud::Error);
  EXPECT_THROW(saveFigure(*sinePlot(10), "x.svg"), spud::InputError);
}

}  // namespace
