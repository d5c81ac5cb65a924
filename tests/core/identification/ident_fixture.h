#pragma once
// The default 1:210 lower-leg substructure and noise-free synthetic records of it.
#include <random>

#include "core/identification/identify.h"
#include "core/identification/synthetic_record.h"
#include "core/model/builtin_rigs.h"

namespace spud::test {

struct LowerLegCase {
  Session session = builtinSession("lab-1to210");
  std::vector<Location> stations{Location::onLeg(0, 0.143), Location::onLeg(0, 0.286), Location::onLeg(0, 0.428)};
  FrameModel model = buildFrameModel(session.rig, stations);
  StructuralMatrices s = structuralMatrices(model);
  std::vector<OutputSpec> internal{outputForQuantity("acceleration_x", stations[0], "CH6"),
                                   outputForQuantity("acceleration_x", stations[1], "CH5")};
  ident::SubstructureParameters truth{session.rig.legs[0].support.kr.value(), session.rig.damping.alpha,
                                      session.rig.damping.beta};
  ident::SubstructureRecord record(std::uint64_t seed, double noisePct = 0.0) const {
    ident::SyntheticRecordOptions o;
    o.seed = seed;
    o.noisePercent = noisePct;
    return ident::synthesizeRecord(model, s, 0, 0.428, internal, o);
  }
};

// `rec` with white noise added to every channel, inputPct (interface) and outputPct
// (internal) of the channel's RMS, and declared (SubstructureRecord::whiteNoiseRms) so that
// the objectives know the floor.
inline ident::SubstructureRecord withDeclaredNoise(ident::SubstructureRecord rec, double inputPct, double outputPct,
                                                   std::mt19937_64& rng) {
  std::normal_distribution<double> unit;
  const Eigen::Index channels = 3 + rec.internal.rows();
  rec.whiteNoiseRms.resize(channels);
  for (Eigen::Index ch = 0; ch < channels; ++ch) {
    auto row = ch < 3 ? rec.interface.row(ch) : rec.internal.row(ch - 3);
    const double sigma = (ch < 3 ? inputPct : outputPct) / 100.0 * std::sqrt(row.squaredNorm() / static_cast<double>(row.size()));
    for (Eigen::Index j = 0; j < row.size(); ++j) row[j] += sigma * unit(rng);
    rec.whiteNoiseRms[ch] = sigma;
  }
  return rec;
}

// One case per test executable: the model and its reduction are built once.
inline const LowerLegCase& lab() {
  static const LowerLegCase c;
  return c;
}

}  // namespace spud::test
