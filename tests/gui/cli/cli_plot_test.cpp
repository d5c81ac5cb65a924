// spudlab-cli plot: every kind writes a PNG of the expected size with ink and a valid
// PDF; bad kinds and missing inputs fail with a message and a non-zero exit.
#include <gtest/gtest.h>

#include <QFile>
#include <QImage>
#include <cstdio>
#include <filesystem>
#include <sys/wait.h>
#include <unistd.h>

#include "pixel_stats.h"
#include "support/cli_run.h"
#include "support/expect_close.h"

namespace {
namespace fs = std::filesystem;

using spud::test::CliRun;
CliRun cli(const std::string& args) { return spud::test::runCli(args, "&1"); }

class CliPlot : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("spudlab-cli-plot-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

const std::string kSession = spud::test::resourcePath("sessions/default");

void expectPng(const std::string& file, QSize size) {
  QImage img;
  ASSERT_TRUE(img.load(QString::fromStdString(file), "PNG")) << file;
  EXPECT_EQ(img.size(), size);
  EXPECT_GT(spud::test::nonWhitePixels(img), size.width() * size.height() / 100);
}

void expectPdf(const std::string& file) {
  QFile f(QString::fromStdString(file));
  ASSERT_TRUE(f.open(QIODevice::ReadOnly)) << file;
  const QByteArray b = f.readAll();
  EXPECT_TRUE(b.startsWith("%PDF-"));
  EXPECT_TRUE(b.trimmed().endsWith("%%EOF"));
}

TEST_F(CliPlot, RigWritesPngAndPdf) {
  CliRun r = cli("plot rig " + kSession + " --out " + path("rig.png") + " --width 600 --height 700");
  ASSERT_EQ(r.rc, 0) << r.out;
  expectPng(path("rig.png"), QSize(600, 700));
  r = cli("plot rig " + kSession + " --out " + path("rig.pdf"));
  ASSERT_EQ(r.rc, 0) << r.out;
  expectPdf(path("rig.pdf"));
}

TEST_F(CliPlot, ModesAndFrfOfTheDefaultSession) {
  CliRun r = cli("plot modes " + kSession + " --count 3 --out " + path("modes.png") + " --width 900 --height 500");
  ASSERT_EQ(r.rc, 0) << r.out;
  expectPng(path("modes.png"), QSize(900, 500));
  r = cli("plot frf " + kSession + " --out " + path("frf.png") + " --width 800 --height 500 --json");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("\"kind\": \"frf\""), std::string::npos) << r.out;
  expectPng(path("frf.png"), QSize(800, 500));
  r = cli("plot frf lab-1to210 --out " + path("frf.pdf"));
  ASSERT_EQ(r.rc, 0) << r.out;
  expectPdf(path("frf.pdf"));
}

TEST_F(CliPlot, ExcitationOfAWrittenDriveFile) {
  CliRun r = cli("excite --out " + path("drive") + " --count 1 --band 200,500");
  ASSERT_EQ(r.rc, 0) << r.out;
  std::string wav;
  for (const auto& e : fs::directory_iterator(dir_ / "drive"))
    if (e.path().extension() == ".wav") wav = e.path().string();
  ASSERT_FALSE(wav.empty());
  r = cli("plot excitation " + kSession + " --wav " + wav + " --out " + path("exc.png") + " --width 900 --height 600");
  ASSERT_EQ(r.rc, 0) << r.out;
  expectPng(path("exc.png"), QSize(900, 600));
  r = cli("plot excitation " + kSession + " --wav " + wav + " --out " + path("exc.pdf"));
  ASSERT_EQ(r.rc, 0) << r.out;
  expectPdf(path("exc.pdf"));
}

TEST_F(CliPlot, ScopeRecordWithClipping) {
  const std::string csv = spud::test::testDataPath("scope/keysight-overflow-markers.csv");
  CliRun r = cli("plot scope " + kSession + " --record " + csv + " --out " + path("scope.png") + " --width 800 --height 500");
  ASSERT_EQ(r.rc, 0) << r.out;
  expectPng(path("scope.png"), QSize(800, 500));
  QImage img(QString::fromStdString(path("scope.png")));
  EXPECT_GT(spud::test::pixelsNear(img, QColor(213, 0, 0), 50), 20);  // clipped samples marked
}

TEST_F(CliPlot, RefusalsNameTheProblem) {
  CliRun r = cli("plot pie " + kSession + " --out " + path("x.png"));
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("unknown plot kind"), std::string::npos) << r.out;
  r = cli("plot excitation " + kSession + " --out " + path("x.png"));
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("--wav"), std::string::npos) << r.out;
  r = cli("plot rig " + kSession + " --out " + path("x.svg"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find(".svg"), std::string::npos) << r.out;
  r = cli("plot rig " + kSession);
  EXPECT_EQ(r.rc, 2);
  EXPECT_FALSE(fs::exists(path("x.png")));
}

}  // namespace
