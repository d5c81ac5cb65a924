#include "acquisition/substructure/substructure_records.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "acquisition/channel_map.h"
#include "acquisition/scope/scope_import.h"
#include "core/dsp/differentiate.h"
#include "core/dsp/quantisation.h"
#include "core/util/error.h"

namespace spud::acq {

SubstructureSensors planSubstructureSensors(const Session& s) {
  if (!s.identification) throw InputError("session.json", "the session has no identification block");
  const SubstructureSpec& ss = s.identification->substructure;
  SubstructureSensors p;
  for (int i = 0; i < static_cast<int>(s.channels.size()); ++i) {
    const ChannelSpec& c = s.channels[i];
    if (c.quantity == "force") p.force = i;
    if (c.at.leg != ss.leg) continue;
    const bool atInterface = std::abs(c.at.height - ss.interfaceHeight) < 1e-9;
    if (atInterface && c.quantity == "acceleration_x") p.interfaceChannel[0] = i;
    if (atInterface && c.quantity == "acceleration_y") p.interfaceChannel[1] = i;
    if (atInterface && c.quantity == "angular_acceleration") p.interfaceChannel[2] = i, p.gyro = false;
    if (atInterface && c.quantity == "angular_velocity" && p.interfaceChannel[2] < 0) p.interfaceChannel[2] = i, p.gyro = true;
    if (!atInterface && c.at.height < ss.interfaceHeight && c.quantity == "acceleration_x") p.internal.push_back(i);
  }
  const char* names[3] = {"acceleration_x", "acceleration_y", "angular_velocity (or angular_acceleration)"};
  for (int k = 0; k < 3; ++k)
    if (p.interfaceChannel[k] < 0)
      throw InputError("session.json channels", std::string("identification needs ") + names[k] + " at the interface (leg " +
                                                    std::to_string(ss.leg) + ", height " + std::to_string(ss.interfaceHeight) +
                                                    " m); no channel measures it");
  if (p.internal.empty())
    throw InputError("session.json channels", "identification needs at least one acceleration_x channel on leg " +
                                                  std::to_string(ss.leg) + " below the interface");
  return p;
}

std::vector<OutputSpec> internalOutputs(const Session& s, const SubstructureSensors& plan) {
  std::vector<OutputSpec> out;
  for (int i : plan.internal) out.push_back(outputForQuantity("acceleration_x", s.channels[i].at, s.channels[i].channel));
  return out;
}

ident::SubstructureRecord loadSubstructureRecord(const Session& s, std::size_t index, const SubstructureSensors& plan,
                                                 std::vector<RecordedChannel>* recorded) {
  const DynamicTestSpec& t = s.dynamicTests.at(index);
  const std::string field = "dynamic_tests[" + std::to_string(index) + "].record";
  const std::filesystem::path path = s.resolve(t.record, field);
  const ScopeRecord rec = importScopeCsv(path);
  ConditioningOptions co;
  co.dc = DcRemoval::WholeRecord;
  const std::vector<PhysicalSignal> sig = applyChannelMap(rec, s.channels, co, "session.json channels");
  auto find = [&](int channelIndex) -> const PhysicalSignal& {
    for (const auto& x : sig)
      if (x.channel == s.channels[channelIndex].channel && x.quantity == s.channels[channelIndex].quantity) return x;
    throw InputError(path.string(), "channel " + s.channels[channelIndex].channel + " is missing");
  };
  auto row = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  };
  const PhysicalSignal& first = find(plan.interfaceChannel[0]);
  const Eigen::Index n = static_cast<Eigen::Index>(first.values.size());
  ident::SubstructureRecord r;
  r.label = t.label;
  r.sampleRate = 1.0 / first.sampleInterval;
  r.interface.resize(3, n);
  for (int k = 0; k < 3; ++k) r.interface.row(k) = row(find(plan.interfaceChannel[k]).values).transpose();
  if (recorded) {
    recorded->clear();
    for (int k = 0; k < 3; ++k) recorded->push_back({s.channels[plan.interfaceChannel[k]].channel, r.interface.row(k).transpose()});
    for (int i : plan.internal) recorded->push_back({s.channels[i].channel, row(find(i).values)});
  }
  r.internal.resize(static_cast<Eigen::Index>(plan.internal.size()), n);
  for (size_t i = 0; i < plan.internal.size(); ++i)
    r.internal.row(static_cast<Eigen::Index>(i)) = row(find(plan.internal[i]).values).transpose();
  r.quantisationStep.resize(3 + r.internal.rows());
  for (Eigen::Index c = 0; c < r.quantisationStep.size(); ++c)
    r.quantisationStep[c] = dsp::quantisationStep(ident::channelRow(r, c).transpose());
  if (plan.gyro) r.interface.row(2) = dsp::spectralDerivative(r.interface.row(2).transpose(), r.sampleRate).transpose();
  r.gyroDifferentiated = plan.gyro;
  if (plan.force >= 0) r.force = row(find(plan.force).values);
  return r;
}

std::vector<std::size_t> shakerRecordIndices(const Session& s, const std::set<std::string>& labels) {
  const auto& tests = s.dynamicTests;
  std::string all;
  for (const DynamicTestSpec& t : tests) {
    if (!all.empty()) all += ", ";
    all += t.label;
  }
  for (const std::string& w : labels) {
    const bool found = std::any_of(tests.begin(), tests.end(), [&](const DynamicTestSpec& t) { return t.label == w; });
    if (!found) {
      std::string m = "no shaker record labelled '";
      m += w;
      m += "' (the session has ";
      m += all.empty() ? "none" : all;
      m += ")";
      throw InputError("--records", m);
    }
  }
  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < tests.size(); ++i)
    if (labels.empty() || labels.count(tests[i].label)) chosen.push_back(i);
  if (chosen.empty()) throw InputError("session.json dynamic_tests", "the session has no shaker record");
  return chosen;
}

}  // namespace spud::acq
