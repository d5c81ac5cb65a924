// The prototype's numerical study (thesis chapter 3): records of substructure 2 (the
// windward leg from the spudcan to its 60 m node) under JONSWAP waves, made by the complete
// model's exact transfer functions (synthesizeWaveRecord), and the identification's view of
// them. The study itself is bench/prototype_study.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "core/hydro/jonswap.h"
#include "core/identification/objectives.h"
#include "core/identification/synthetic_record.h"
#include "core/model/builtin_rigs.h"

using namespace spud;
using namespace spud::ident;

namespace {

struct Prototype {
  static constexpr double kInterface = 60.0;
  RigSpec rig = prototypeRig(PrototypeFoundation::Franklin);
  std::vector<Location> stations = internalStations();
  FrameModel model = buildFrameModel(rig, stations);
  StructuralMatrices s = structuralMatrices(model);
  std::vector<OutputSpec> internal = accelerometers();
  SubstructureParameters truth{*rig.legs[0].support.kr, rig.damping.alpha, rig.damping.beta};

  std::vector<Location> internalStations() const {
    std::vector<Location> out;
    const FrameModel nodesOnly = buildFrameModel(rig);  // (a range-for over a temporary's nodes() would dangle)
    for (const FrameNode& n : nodesOnly.nodes())
      if (n.leg == 0 && n.height > 1e-9 && n.height < kInterface - 1e-9) out.push_back(Location::onLeg(0, n.height));
    return out;
  }
  std::vector<OutputSpec> accelerometers() const {
    std::vector<OutputSpec> out;
    for (const Location& at : stations) out.push_back(outputForQuantity("acceleration_x", at, "internal"));
    return out;
  }
  SubstructureRecord record(double noisePct) const {
    WaveRecordOptions o;
    o.noisePercent = noisePct;
    o.seed = 3;
    return synthesizeWaveRecord(model, s, hydro::franklinSea(), 0, kInterface, internal, o);
  }
};

const Prototype& proto() {
  static const Prototype p;
  return p;
}

ObjectiveOptions studyOptions() {  // as bench/prototype_study.cpp
  ObjectiveOptions o;
  o.bandLowHz = 0.04;
  o.bandHighHz = 3.0;
  o.skipSeconds = 30.0;
  o.endTrimSeconds = 5.0;
  return o;
}

}  // namespace

TEST(WaveRecord, TheSubstructureModelFitsTheCompleteJackUpAtTheTrueFixity) {
  // The loads the waves put inside the substructure are the model's only error: noise-free,
  // the in-band residual at the truth is small, and a 5% change of kr shows, if weakly
  // (measured: the eq. 3.5 sum grows by 1.50 and 1.45 times; why 5% input noise matters).
  const Prototype& p = proto();
  const ReducedSubstructure reduced(p.model, 0, Prototype::kInterface, p.internal);
  const SubstructureRecord rec = p.record(0.0);
  ASSERT_EQ(rec.internal.rows(), static_cast<Eigen::Index>(p.internal.size()));
  const TimeDomainObjective t(reduced, rec, studyOptions());
  EXPECT_FALSE(t.weighted());  // no noise, no floor
  const Eigen::VectorXd r = t.residuals(p.truth);
  const double relRms = std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
  SubstructureParameters stiffer = p.truth, softer = p.truth;
  stiffer.supportKr *= 1.05;
  softer.supportKr /= 1.05;
  const double atTruth = 1.0 / t.fitness(p.truth), up = 1.0 / t.fitness(stiffer), down = 1.0 / t.fitness(softer);
  std::cout << "[wave record] relative residual RMS at the truth " << relRms << "; eq. 3.5 sum " << atTruth << ", at kr x 1.05 " << up
            << ", / 1.05 " << down << "\n";
  EXPECT_LT(relRms, 0.01);
  EXPECT_GT(up, 1.3 * atTruth);
  EXPECT_GT(down, 1.3 * atTruth);
}

TEST(WaveRecord, TheAddedNoiseIsCarriedAndSwitchesTheNoiseWeightOn) {
  const Prototype& p = proto();
  const ReducedSubstructure reduced(p.model, 0, Prototype::kInterface, p.internal);
  const SubstructureRecord clean = p.record(0.0), noisy = p.record(5.0);
  ASSERT_EQ(noisy.whiteNoiseRms.size(), 3 + noisy.internal.rows());
  for (Eigen::Index c = 0; c < noisy.whiteNoiseRms.size(); ++c) {
    const Eigen::RowVectorXd x = c < 3 ? clean.interface.row(c) : clean.internal.row(c - 3);
    const Eigen::RowVectorXd n = (c < 3 ? noisy.interface.row(c) : noisy.internal.row(c - 3)) - x;
    const double rms = std::sqrt(x.squaredNorm() / static_cast<double>(x.size())),
                 noise = std::sqrt(n.squaredNorm() / static_cast<double>(n.size()));
    EXPECT_NEAR(noisy.whiteNoiseRms[c], 0.05 * rms, 1e-12 * rms) << "channel " << c;
    EXPECT_NEAR(noise, noisy.whiteNoiseRms[c], 0.05 * noisy.whiteNoiseRms[c]) << "channel " << c;  // 4096 samples: ~1% sampling error
  }
  EXPECT_TRUE(TimeDomainObjective(reduced, noisy, studyOptions()).weighted());
  EXPECT_TRUE(FrequencyDomainObjective(reduced, noisy, studyOptions()).weighted());
}
