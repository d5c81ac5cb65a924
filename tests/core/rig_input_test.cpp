// Issue 2, check 7: bad rig input gives an error naming the field, never a crash or NaN.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <vector>

#include "core/analysis/modal.h"
#include "core/model/builtin_rigs.h"
#include "core/model/frame_model.h"
#include "core/session/session.h"
#include "core/util/error.h"
#include "support/expect_close.h"

using namespace spud;
using nlohmann::json;

std::string readFileForTest(const std::string& p);

namespace {

json defaultManifest() { return json::parse(readFileForTest(test::resourcePath("sessions/default/session.json"))); }

// The message of the InputError that parsing `j` throws ("" if none).
std::string parseError(const json& j) {
  try {
    parseSession(j, "session.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

std::string readFileForTest(const std::string& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(RigInput, BundledDefaultSessionParses) {
  const Session s = parseSession(defaultManifest(), "session.json");
  EXPECT_EQ(s.rig.legs.size(), 2u);
  EXPECT_EQ(s.channels.size(), 7u);
  ASSERT_TRUE(s.identification.has_value());
  EXPECT_DOUBLE_EQ(s.identification->substructure.interfaceHeight, 0.428);
  EXPECT_FALSE(s.rig.legs[0].support.kx.has_value());  // null = restrained
  EXPECT_DOUBLE_EQ(*s.rig.legs[1].support.kr, 1158.0);
}

TEST(RigInput, NegativeLengthIsNamed) {
  json j = defaultManifest();
  j["rig"]["legs"][1]["length"] = -0.571;
  EXPECT_EQ(parseError(j), "session.json: rig.legs[1].length: leg length must be a positive finite number, got -0.571");
}

TEST(RigInput, MissingFieldIsNamed) {
  json j = defaultManifest();
  j["rig"]["legs"][0].erase("E");
  EXPECT_EQ(parseError(j), "session.json: rig.legs[0].E: required field is missing");
}

TEST(RigInput, WrongTypeIsNamed) {
  json j = defaultManifest();
  j["rig"]["hull"]["mass"] = "8.4 kg";
  EXPECT_EQ(parseError(j), "session.json: rig.hull.mass: expected a number, got a string");
}

TEST(RigInput, SensorAboveTheLegIsNamed) {
  json j = defaultManifest();
  j["channels"][2]["at"]["height"] = 0.7;
  EXPECT_EQ(parseError(j), "session.json: channels[2].at: height 0.7 m is not on leg 0 (0 to 0.571 m above its pivot)");
}

TEST(RigInput, UnknownFormatVersionIsRefused) {
  json j = defaultManifest();
  j["format"] = "spudlab-session/2";
  EXPECT_EQ(parseError(j), "session.json: format: unsupported session format 'spudlab-session/2' (this SpudLab reads spudlab-session/1)");
}

TEST(RigInput, AFineMeshSoftModeIsNotAMechanismButAFineFreeStructureIs) {
  // With 4 mm elements the highest element modes reach ~1e16 (rad/s)^2, so the 8.8 Hz sway
  // mode falls below 1e-12 lambda_max; it is a real mode (K has no zero pivot) and must
  // converge to the coarse mesh's value, while a free structure stays a mechanism.
  RigSpec r = labRig1to210();
  const double coarse = modalAnalysis(buildFrameModel(r)).omega[0];
  for (double h : {0.004}) {
    r.maxElementLength = h;
    const double fine = modalAnalysis(buildFrameModel(r)).omega[0];
    EXPECT_NEAR(fine / coarse, 1.0, 1e-3) << h;
    RigSpec freeRig = r;
    for (LegSpec& l : freeRig.legs) l.support = {0.0, 0.0, 0.0, "free"};
    EXPECT_THROW(modalAnalysis(buildFrameModel(freeRig)), NumericalError) << h;
    EXPECT_THROW(naturalFrequencies(buildFrameModel(freeRig)), NumericalError) << h;
    EXPECT_EQ(naturalFrequencies(buildFrameModel(r))[0], fine) << h;  // the soft mode, not a mechanism
  }
}

TEST(RigInput, NaturalFrequenciesAloneAreModalAnalysisFrequenciesBitForBit) {
  // The fits' eigenvalues-only solve must not move any result: the same numbers exactly.
  RigSpec soft = labRig1to210();
  for (LegSpec& l : soft.legs) l.support.kr = 5.0;
  RigSpec fine = labRig1to210();
  fine.maxElementLength = 0.01;
  for (const RigSpec& r : {labRig1to210(), soft, fine}) {
    const FrameModel m = buildFrameModel(r);
    const Eigen::VectorXd all = modalAnalysis(m).omega, alone = naturalFrequencies(m);
    ASSERT_EQ(alone.size(), all.size());
    EXPECT_EQ(alone, all);
  }
}

TEST(RigInput, SelectedModeShapesAreModalAnalysisShapes) {
  // The inverse iteration's shapes against the full solver's, with the frequencies bit for
  // bit. The translational support springs of the diagnosis's mode-pairing case put the
  // fore and aft legs' first bending modes close together (237.7 and 241.2 Hz there).
  RigSpec soft = labRig1to210();
  soft.legs.at(0).support.kx = 182813.0;
  soft.legs.at(1).support.kx = 2.0 * 182813.0;
  for (const RigSpec& r : {labRig1to210(), soft}) {
    const FrameModel m = buildFrameModel(r);
    const ModalResult all = modalAnalysis(m);
    const SelectedModes some = selectedModes(m, [](const Eigen::VectorXd& omega) {
      std::vector<Eigen::Index> k{0, 1, 2, 3, 7, omega.size() - 1};
      return k;
    });
    EXPECT_EQ(some.omega, all.omega);
    ASSERT_EQ(some.selected, (std::vector<Eigen::Index>{0, 1, 2, 3, 7, all.omega.size() - 1}));
    for (size_t j = 0; j < some.selected.size(); ++j) {
      const Eigen::VectorXd a = all.phi.col(some.selected[j]), b = some.phi.col(static_cast<Eigen::Index>(j));
      EXPECT_NEAR(std::abs(a.dot(m.M() * b)), 1.0, 1e-9) << "mode " << some.selected[j] + 1;  // both mass-normalised
      EXPECT_NEAR(b.dot(m.M() * b), 1.0, 1e-9);
    }
  }
}

TEST(RigInput, FreeStructureIsAMechanismNotANaN) {
  RigSpec r = labRig1to210();
  for (LegSpec& l : r.legs) l.support = {0.0, 0.0, 0.0, "free"};
  for (const auto& solve : std::vector<std::function<void(const FrameModel&)>>{
           [](const FrameModel& m) { modalAnalysis(m); }, [](const FrameModel& m) { naturalFrequencies(m); },
           [](const FrameModel& m) { selectedModes(m, [](const Eigen::VectorXd&) { return std::vector<Eigen::Index>{0}; }); }}) {
    try {
      solve(buildFrameModel(r));
      FAIL() << "a free structure must be refused";
    } catch (const NumericalError& e) {
      EXPECT_NE(std::string(e.what()).find("mechanism"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("rig.legs[].support"), std::string::npos) << e.what();
    }
  }
}

TEST(RigInput, BucklingAxialLoadIsReported) {
  RigSpec r = labRig1to210();
  for (LegSpec& l : r.legs) l.support.kr = 0.0;  // pinned bases: low buckling load
  r.hull.mass = 1e4;                              // 98 kN on tubes that buckle at a few hundred N
  EXPECT_THROW(modalAnalysis(buildFrameModel(r)), NumericalError);
  EXPECT_THROW(naturalFrequencies(buildFrameModel(r)), NumericalError);
}

TEST(RigInput, PathsLeavingTheSessionFolderAreRefused) {
  Session s;
  s.folder = "/tmp/session";
  EXPECT_THROW(s.resolve("../etc/passwd", "dynamic_tests[0].record"), InputError);
  EXPECT_THROW(s.resolve("/etc/passwd", "dynamic_tests[0].record"), InputError);
  EXPECT_EQ(s.resolve("dynamic/F01.csv", "x"), std::filesystem::path("/tmp/session/dynamic/F01.csv"));
}

TEST(RigInput, WriteThenReadKeepsTheRigAndUnknownFields) {
  Session s = parseSession(defaultManifest(), "session.json");
  s.raw["written_by_another_tool"] = {{"x", 1}};
  s.rig.legs[0].support.kr = 600.0;
  const auto dir = std::filesystem::temp_directory_path() / ("spudlab_rig_roundtrip_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  writeSession(s, dir);
  const Session back = readSession(dir);
  EXPECT_DOUBLE_EQ(*back.rig.legs[0].support.kr, 600.0);
  EXPECT_EQ(back.raw["written_by_another_tool"]["x"], 1);
  EXPECT_EQ(back.channels.size(), s.channels.size());
  std::filesystem::remove_all(dir);
}

TEST(RigInput, EditedChannelMapIsWrittenAndKeepsUnknownChannelFields) {
  Session s = parseSession(defaultManifest(), "session.json");
  ASSERT_GE(s.channels.size(), 3u);
  s.raw["channels"][1]["calibrated_on"] = "2026-11-30";  // another tool's field on CH2
  s.channels[1].sensitivity = 512.5;
  s.channels[1].sign = -1.0;
  s.channels[2].delay = 2e-5;
  ChannelSpec extra = s.channels[0];
  extra.channel = "CH8";
  s.channels.push_back(extra);
  s.channels.erase(s.channels.begin());  // CH1 removed: every later entry moves up one index
  validateChannelMap(s.channels, s.rig);
  const nlohmann::json j = sessionToJson(s);
  const Session back = parseSession(j, "written");
  ASSERT_EQ(back.channels.size(), s.channels.size());
  for (size_t i = 0; i < s.channels.size(); ++i) {
    EXPECT_EQ(back.channels[i].channel, s.channels[i].channel);
    EXPECT_EQ(back.channels[i].quantity, s.channels[i].quantity);
    EXPECT_EQ(back.channels[i].sensitivity, s.channels[i].sensitivity);
    EXPECT_EQ(back.channels[i].sign, s.channels[i].sign);
    EXPECT_EQ(back.channels[i].delay, s.channels[i].delay);
    EXPECT_EQ(back.channels[i].at.leg, s.channels[i].at.leg);
    EXPECT_EQ(back.channels[i].at.height, s.channels[i].at.height);
  }
  // CH2's unknown field follows CH2 to its new index, and only CH2.
  for (const auto& c : j["channels"])
    EXPECT_EQ(c.contains("calibrated_on"), c["channel"] == "CH2") << c;
}

TEST(RigInput, ChannelMapEditsGetTheSessionFilesChecks) {
  const Session s = parseSession(defaultManifest(), "session.json");
  auto refused = [&](auto edit, const std::string& field) {
    std::vector<ChannelSpec> c = s.channels;
    edit(c);
    try {
      validateChannelMap(c, s.rig);
      ADD_FAILURE() << "accepted an edit of " << field;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  refused([](auto& c) { c[1].channel = c[0].channel; }, "channels[1].channel");
  refused([](auto& c) { c[2].quantity = "temperature"; }, "channels[2].quantity");
  refused([](auto& c) { c[0].sensitivity = 0.0; }, "channels[0].sensitivity");
  refused([](auto& c) { c[1].sign = 0.5; }, "channels[1].sign");
  refused([](auto& c) { c[1].at = Location::onLeg(9, 0.1); }, "channels[1].at");
  refused([](auto& c) { c[1].at = Location::onLeg(0, 99.0); }, "channels[1].at");
  EXPECT_NO_THROW(validateChannelMap(s.channels, s.rig));
}

TEST(RigInput, EditedIdentificationBlockIsWrittenCheckedAndKeepsUnknownFields) {
  Session s = parseSession(defaultManifest(), "session.json");
  ASSERT_TRUE(s.identification);
  s.raw["identification"]["note"] = "bounds from the 2026-12 spring test";
  s.identification->unknowns = {{"support_kr", 300.0, 1200.0}, {"beta", 0.0, 1e-5}};
  s.identification->bandLowHz = 220.0;
  validateIdentification(*s.identification, s.rig);
  const nlohmann::json j = sessionToJson(s);
  EXPECT_EQ(j["identification"]["note"], "bounds from the 2026-12 spring test");
  const Session back = parseSession(j, "written");
  ASSERT_TRUE(back.identification);
  EXPECT_EQ(back.identification->bandLowHz, 220.0);
  ASSERT_EQ(back.identification->unknowns.size(), 2u);  // alpha removed
  for (const UnknownBounds& u : back.identification->unknowns)
    EXPECT_TRUE((u.name == "support_kr" && u.min == 300.0 && u.max == 1200.0) || (u.name == "beta" && u.max == 1e-5)) << u.name;
  EXPECT_EQ(back.identification->samples, s.identification->samples);
  EXPECT_EQ(back.identification->skipSeconds, s.identification->skipSeconds);

  IdentificationSpec bad = *s.identification;
  bad.unknowns[0].min = 2000.0;  // above max
  EXPECT_THROW(validateIdentification(bad, s.rig), InputError);
  bad = *s.identification;
  bad.bandHighHz = 100.0;  // below low
  try {
    validateIdentification(bad, s.rig);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("identification.band_hz"), std::string::npos) << e.what();
  }
}

TEST(RigInput, TheNoiseWindowReadsWritesBackAndIsCheckedNamingTheField) {
  // identification.noise_window_s, an addition to v1: [begin, end] s of the shaker records.
  nlohmann::json m = defaultManifest();
  EXPECT_FALSE(parseSession(m, "session.json").identification->hasNoiseWindow());  // absent: none
  m["identification"]["noise_window_s"] = {2.5, 4.9};
  const Session s = parseSession(m, "session.json");
  EXPECT_EQ(s.identification->noiseBeginSeconds, 2.5);
  EXPECT_EQ(s.identification->noiseEndSeconds, 4.9);
  const Session back = parseSession(sessionToJson(s), "written");
  EXPECT_EQ(back.identification->noiseBeginSeconds, 2.5);
  EXPECT_EQ(back.identification->noiseEndSeconds, 4.9);
  for (const nlohmann::json& bad : {nlohmann::json{4.9, 2.5}, nlohmann::json{-1.0, 2.0}, nlohmann::json{1.0}, nlohmann::json("2.5-4.9")}) {
    m["identification"]["noise_window_s"] = bad;
    try {
      parseSession(m, "session.json");
      ADD_FAILURE() << "accepted " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("identification.noise_window_s"), std::string::npos) << e.what();
    }
  }
}
