// The written session: readSession reads it, the importer and the channel map return the
// clean signals within the noise and quantisation applied, the static tables read back,
// refusals, and the case library in tests/vlab/cases generated at test time.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "acquisition/channel_map.h"
#include "acquisition/scope/scope_import.h"
#include "acquisition/sensor_units.h"
#include "calibration/static/springs_csv.h"
#include "core/session/session.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"
#include "support/expect_close.h"
#include "tools/virtual_lab/virtual_lab.h"
#include "vlab_fixtures.h"

namespace spud::vlab {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

double rms(const Eigen::VectorXd& x) { return std::sqrt((x.array() - x.mean()).square().mean()); }

// Every record read back through the importer and the channel map against the clean
// signals: error RMS within the noise and the quantisation that the truth says were
// applied.
void checkRoundTrip(const VlabCase& c, const std::string& tag) {
  const VirtualLab lab(c);
  const fs::path dir = test::tempDir(tag);
  std::vector<CleanRecord> clean;
  const json truth = lab.writeSession(dir / "session", dir / "truth.json", false, &clean);
  const Session s = readSession(dir / "session");
  ASSERT_EQ(s.dynamicTests.size(), static_cast<std::size_t>(c.shaker.records));
  ASSERT_EQ(s.impactTests.size(), static_cast<std::size_t>(c.impact.records));
  ASSERT_EQ(clean.size(), truth["records"].size());
  for (std::size_t r = 0; r < clean.size(); ++r) {
    const CleanRecord& cr = clean[r];
    const acq::ScopeRecord rec = acq::importScopeCsv(s.resolve(cr.record, "test"));
    EXPECT_EQ(rec.samples(), static_cast<std::size_t>(c.scope.points));
    EXPECT_NEAR(rec.sampleInterval, cr.sampleInterval, 1e-9 * cr.sampleInterval);
    std::vector<ChannelSpec> chans;
    for (const std::string& n : cr.channels)
      for (const ChannelSpec& ch : s.channels)
        if (ch.channel == n) chans.push_back(ch);
    const auto phys = acq::applyChannelMap(rec, chans);
    for (std::size_t k = 0; k < phys.size(); ++k) {
      const ChannelSpec& ch = chans[k];
      const json& scr = truth["records"][r]["screens"][ch.channel];
      const double vps = ch.sensitivity * acq::parseSensitivityUnit(ch.unit, "test").voltsPerSi;
      const Eigen::VectorXd got = Eigen::Map<const Eigen::VectorXd>(phys[k].values.data(), phys[k].values.size());
      const Eigen::VectorXd want = cr.si.row(static_cast<Eigen::Index>(k)).transpose();
      const Eigen::VectorXd err = got - want;
      const double noise = scr["noise_rms_v"].get<double>() / vps, q = scr["lsb_v"].get<double>() / vps / std::sqrt(12.0);
      const double dc = scr["dc_offset_v"].get<double>() / vps;
      // Quantisation biases the mean by at most half an LSB; noise averages out.
      EXPECT_NEAR(err.mean(), dc, 0.5 * std::sqrt(12.0) * q * 1.01 + 4 * noise / std::sqrt(err.size()))
          << cr.record << " " << ch.channel;
      // Uniform quantisation error only when the signal moves; a quiet trace rounds the
      // same way every sample, so the bound is loose by 30%.
      EXPECT_LT(rms(err), 1.3 * std::hypot(noise, q) + 1e-9 * rms(want)) << cr.record << " " << ch.channel;
      if (noise > 2 * q) {
        EXPECT_GT(rms(err), 0.85 * noise) << cr.record << " " << ch.channel;
      }
      EXPECT_EQ(scr["clipped_samples"].get<int>(), 0);
      // The trace spans 60-80% of the 8-division screen.
      const double span = (want.maxCoeff() - want.minCoeff()) * vps, screen = 8 * scr["volts_per_div"].get<double>();
      EXPECT_GT(span / screen, 0.5) << cr.record << " " << ch.channel;
      EXPECT_LT(span / screen, 0.85) << cr.record << " " << ch.channel;
    }
  }
  fs::remove_all(dir);
}

TEST(VlabSession, CleanSessionReadsBackThroughImporterAndChannelMap) { checkRoundTrip(test::smallCase(), "clean0"); }

TEST(VlabSession, NoisySessionsReadBackWithinTheNoiseApplied) {
  for (double p : {5.0, 10.0}) {
    VlabCase c = test::smallCase();
    c.noisePercent = p;
    c.scope.shakerLayout = acq::ScopeFormat::Rigol;
    c.scope.impactLayout = acq::ScopeFormat::Tektronix;
    checkRoundTrip(c, "noise" + std::to_string(static_cast<int>(p)));
  }
}

TEST(VlabSession, StaticTablesReadBackWithTheTruthSupports) {
  const VlabCase c = test::smallCase();
  const fs::path dir = test::tempDir("static");
  VirtualLab(c).writeSession(dir / "s", dir / "truth.json", false);
  const auto supports = cal::readSpringsCsv(dir / "s/static/springs.csv");
  ASSERT_EQ(supports.size(), 3u);
  for (std::size_t i = 0; i < supports.size(); ++i) {
    double sxy = 0, sxx = 0;
    for (const cal::SpringStep& st : supports[i].steps) {
      const double theta = 0.5 * (st.d1 + st.d2) / 0.065;
      sxy += st.force * 0.065 * theta;
      sxx += theta * theta;
    }
    EXPECT_TRUE(spud::test::relClose(sxy / sxx, c.statics.supports[i].second, 0.01)) << supports[i].name;
  }
  fs::remove_all(dir);
}

TEST(VlabSession, RefusesANonEmptyFolderUnlessForcedAndTruthInsideTheSession) {
  const VlabCase c = test::smallCase(500);
  VlabCase tiny = c;
  tiny.shaker.records = 1;
  tiny.shaker.excitation.count = 1;
  const VirtualLab lab(tiny);
  const fs::path dir = test::tempDir("refuse");
  fs::create_directories(dir / "s");
  writeFileAtomically(dir / "s/keep.txt", "x");
  EXPECT_THROW(lab.writeSession(dir / "s", dir / "t.json", false), InputError);
  EXPECT_TRUE(fs::exists(dir / "s/keep.txt"));
  EXPECT_THROW(lab.writeSession(dir / "s2", dir / "s2/truth.json", false), InputError);
  lab.writeSession(dir / "s", dir / "t.json", true);
  EXPECT_FALSE(fs::exists(dir / "s/keep.txt"));
  EXPECT_TRUE(fs::exists(dir / "s/session.json"));
  EXPECT_TRUE(fs::exists(dir / "t.json"));
  fs::remove_all(dir);
}

// The case library: every case file generates a session that reads back, whose truth
// lists exactly the case's effects, and whose manifest names none of them.
TEST(VlabSession, CaseLibraryGeneratesReadableSessions) {
  const fs::path cases = SPUDLAB_VLAB_CASES;
  const fs::path dir = test::tempDir("library");
  int n = 0;
  std::set<std::string> effectsSeen;
  for (const auto& e : fs::directory_iterator(cases)) {
    if (e.path().extension() != ".json") continue;
    ++n;
    const VlabCase c = readCase(e.path().string());
    const fs::path out = dir / e.path().stem();
    const json truth = VirtualLab(c).writeSession(out, dir / (e.path().stem().string() + ".truth.json"), false);
    const Session s = readSession(out);
    EXPECT_EQ(s.dynamicTests.size(), static_cast<std::size_t>(c.shaker.records)) << e.path();
    const std::string manifest = readFile(out / "session.json");
    for (const EffectInfo& info : effectCatalogue()) {
      EXPECT_EQ(manifest.find(info.name), std::string::npos) << e.path() << " names " << info.name;
      if (truth["effects"].contains(info.name)) effectsSeen.insert(info.name);
    }
    EXPECT_EQ(json::parse(readFile(e.path()))["effects"].size(), truth["effects"].size()) << e.path();
  }
  EXPECT_GE(n, 13);
  EXPECT_EQ(effectsSeen.size(), effectCatalogue().size());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace spud::vlab
