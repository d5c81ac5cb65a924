#include "tools/virtual_lab/virtual_lab.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "acquisition/excitation/excitation_set.h"
#include "acquisition/scope/scope_writer.h"
#include "acquisition/sensor_units.h"
#include "core/analysis/frequency_response.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"
#include "core/util/rng.h"
#include "tools/virtual_lab/measurement_chain.h"
#include "tools/virtual_lab/modal_integrator.h"
#include "tools/virtual_lab/static_tables.h"

namespace spud::vlab {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string twoDigits(int i) {
  char b[16];
  std::snprintf(b, sizeof b, "%02d", i);
  return b;
}

json channelJson(const ChannelSpec& c) {
  json j = {{"channel", c.channel}, {"quantity", c.quantity}, {"at", locationToJson(c.at)},
            {"sensitivity", c.sensitivity}, {"unit", c.unit}};
  if (c.sign != 1.0) j["sign"] = c.sign;
  if (c.delay != 0.0) j["delay"] = c.delay;
  return j;
}

std::vector<int> allChannels(const VlabCase& c) {
  std::vector<int> v;
  for (int i = 0; i < static_cast<int>(c.session.channels.size()); ++i) v.push_back(i);
  return v;
}

int channelIndex(const VlabCase& c, const std::string& name, const std::string& field) {
  for (int i = 0; i < static_cast<int>(c.session.channels.size()); ++i)
    if (c.session.channels[i].channel == name) return i;
  throw InputError(field, "no channel '" + name + "' in the session's channel map");
}

// Nominal (manifest) model frequencies, Hz.
Eigen::VectorXd nominalFrequencies(const RigSpec& rig, int count) {
  const FrameModel m = buildFrameModel(rig);
  Eigen::VectorXd w;
  Eigen::MatrixXd phi;
  solveModes(m.K(), m.M(), w, phi);
  return w.head(std::min<Eigen::Index>(count, w.size())) / (2.0 * std::numbers::pi);
}

std::vector<double> toStd(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

VirtualLab::VirtualLab(VlabCase c) : case_(std::move(c)) {
  truth_ = buildTruthModel(case_);
  hullLoad_ = forcePattern(truth_.model, Location::hull(), Component::U);
  if (case_.effects.channelSkew) channelIndex(case_, case_.effects.channelSkew->channel, "effects.channel_skew.channel");
  if (case_.effects.sensorPosition)
    channelIndex(case_, case_.effects.sensorPosition->channel, "effects.sensor_position.channel");
}

Eigen::MatrixXd VirtualLab::simulateSampled(const Eigen::VectorXd& f, double h, double rateHz, int points,
                                            const std::vector<int>& channels) const {
  const double T = 1.0 / rateHz;
  std::vector<FrictionPivot> friction;
  if (case_.effects.supportFriction && case_.effects.supportFriction->moment > 0)
    for (int leg : case_.effects.supportFriction->legs) {
      if (leg >= static_cast<int>(truth_.rig.legs.size())) throw InputError("effects.support_friction.legs", "no leg " + std::to_string(leg));
      const int node = truth_.model.nodeAt(Location::onLeg(leg, 0.0), "support pivot");
      const Eigen::RowVectorXd row = truth_.model.selector(node, Component::Theta);
      if (row.norm() > 0) friction.push_back({row, case_.effects.supportFriction->moment});
    }
  const ModalIntegrator integ(truth_, h, hullLoad_, friction);
  std::vector<OutputRow> rows;
  std::vector<int> rowOf(channels.size(), -1);
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const ChannelSpec& ch = case_.session.channels[channels[i]];
    const ChannelOutput o = channelOutput(truth_.model, ch.quantity, truth_.channelAt[channels[i]],
                                          "session.channels[" + std::to_string(channels[i]) + "]");
    if (o.isForce) continue;
    rowOf[i] = static_cast<int>(rows.size());
    rows.push_back({o.row, o.spec.derivative});
  }
  const Eigen::MatrixXd yFine = integ.run(f, rows);
  if (!yFine.allFinite()) throw NumericalError("virtual lab: the simulated responses are not finite");
  Eigen::MatrixXd out(static_cast<Eigen::Index>(channels.size()), points);
  const SensorDynamicsEffect* sd = case_.effects.sensorDynamics ? &*case_.effects.sensorDynamics : nullptr;
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const ChannelSpec& ch = case_.session.channels[channels[i]];
    Eigen::VectorXd x = rowOf[i] < 0 ? f : Eigen::VectorXd(yFine.row(rowOf[i]).transpose());
    if (sd) {
      if (ch.quantity == "angular_velocity" || ch.quantity == "angular_acceleration") {
        firstOrderFilter(x, h, sd->gyroHighpassHz, true);
        firstOrderFilter(x, h, sd->gyroLowpassHz, false);
      } else if (ch.quantity.rfind("acceleration", 0) == 0) {
        firstOrderFilter(x, h, sd->accelHighpassHz, true);
      }
    }
    double delay = 0.0;
    if (case_.effects.channelSkew && case_.effects.channelSkew->channel == ch.channel) delay = case_.effects.channelSkew->delay;
    out.row(static_cast<Eigen::Index>(i)) = decimate(x, h, preroll(rateHz), T, points, delay).transpose();
  }
  return out;
}

double VirtualLab::legsCompliance() const { return staticSwayCompliance(truth_.rig); }

json sessionManifest(const VlabCase& c) {
  json j;
  j["format"] = "spudlab-session/1";
  j["name"] = c.session.name;
  j["rig"] = rigToJson(c.session.rig);
  json chans = json::array();
  for (const ChannelSpec& ch : c.session.channels) chans.push_back(channelJson(ch));
  j["channels"] = chans;
  json st = json::object();
  if (c.statics.springs) st["springs"] = {{"file", "static/springs.csv"}, {"half_plate_length", c.statics.halfPlateLength}};
  if (c.statics.legs) st["legs"] = {{"file", "static/legs.csv"}, {"gravity", c.statics.gravity}};
  if (!st.empty()) j["static_tests"] = st;
  json imp = json::array();
  for (int i = 0; i < c.impact.records; ++i) imp.push_back({{"record", "impact/hit" + twoDigits(i + 1) + ".csv"}, {"channels", c.impact.channels}});
  j["impact_tests"] = imp;
  if (c.session.identification) {
    IdentificationSpec id = *c.session.identification;
    // The shaker records' quiet end, for the frequency domain's noise floor: from 1.5 s after
    // the drive (5 decay times of the in-band leg modes, zeta ~0.2% near 280 Hz) to the end,
    // written when it holds two spectral segments of 2048 samples.
    if (c.shaker.records > 0) {
      const acq::ExcitationOptions& o = c.shaker.excitation;
      const double driveEnd = c.shaker.pretrigger + static_cast<double>(acq::recordSamples(o)) / o.sampleRateHz;
      const double begin = std::ceil((driveEnd + 1.5) * 1000.0) / 1000.0,
                   end = static_cast<double>(c.scope.points) / c.scope.shakerRateHz;
      if (end - begin >= 2 * 2048 / c.scope.shakerRateHz) id.noiseBeginSeconds = begin, id.noiseEndSeconds = end;
    }
    j["identification"] = identificationToJson(id);
  }
  json dyn = json::array();
  for (int i = 0; i < c.shaker.records; ++i)
    dyn.push_back({{"excitation", "excitation/" + acq::excitationFileName("force", i, c.shaker.records)},
                   {"record", "dynamic/F" + twoDigits(i + 1) + ".csv"},
                   {"label", "F" + std::to_string(i + 1)}});
  j["dynamic_tests"] = dyn;
  return j;
}

json VirtualLab::writeSession(const fs::path& sessionDir, const fs::path& truthPath, bool overwrite,
                              std::vector<CleanRecord>* clean) const {
  const VlabCase& c = case_;
  // Refuse before any work.
  if (fs::exists(sessionDir)) {
    if (!fs::is_directory(sessionDir)) throw InputError(sessionDir.string(), "exists and is not a folder");
    if (!fs::is_empty(sessionDir) && !overwrite)
      throw InputError(sessionDir.string(), "the folder is not empty (use --force to replace it)");
  }
  const fs::path absSession = fs::weakly_canonical(fs::absolute(sessionDir));
  const fs::path absTruth = fs::weakly_canonical(fs::absolute(truthPath));
  {
    const auto rel = absTruth.lexically_relative(absSession);
    if (!rel.empty() && *rel.begin() != "..")
      throw InputError(truthPath.string(), "the truth must be written outside the session folder");
  }
  const fs::path parent = absSession.parent_path();
  fs::create_directories(parent);
  const fs::path tmp = parent / ("." + absSession.filename().string() + ".vlab-" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  try {
    Rng rng(c.seed);
    json truth;
    truth["format"] = "spudlab-vlab-truth/1";
    truth["case"] = c.name;
    truth["seed"] = c.seed;
    truth["noise_percent"] = c.noisePercent;
    truth["effects"] = effectsToJson(c.effects);
    truth["truth_rig"] = rigToJson(truth_.rig);
    json chTruth = json::array();
    for (std::size_t i = 0; i < c.session.channels.size(); ++i)
      chTruth.push_back({{"channel", c.session.channels[i].channel},
                         {"recorded_at", locationToJson(c.session.channels[i].at)},
                         {"true_at", locationToJson(truth_.channelAt[i])}});
    truth["channels"] = chTruth;
    const int nModes = 8;
    json modes = {{"complete_hz", toStd(truth_.frequencyHz().head(nModes))},
                  {"complete_damping_ratio", toStd(truth_.dampingRatio().head(nModes))},
                  {"nominal_complete_hz", toStd(nominalFrequencies(c.session.rig, nModes))}};
    if (c.session.identification) {
      const auto& sub = c.session.identification->substructure;
      modes["substructure_hz"] = toStd(substructureFrequencies(truth_.rig, sub.leg, sub.interfaceHeight));
      modes["nominal_substructure_hz"] = toStd(substructureFrequencies(c.session.rig, sub.leg, sub.interfaceHeight));
    }
    truth["modes"] = modes;
    truth["simulation"] = {{"integrator", "modal, exact first-order-hold discretisation per mode (all modes kept)"},
                           {"oversampling", c.oversampling},
                           {"element_length_m", truth_.rig.maxElementLength},
                           {"dofs", truth_.model.dofCount()},
                           {"anti_alias", "Blackman-windowed sinc, cut-off 0.42 fs, half-width 24 samples"}};

    // Static tests.
    fs::create_directories(tmp / "static");
    json statics;
    if (c.statics.springs) {
      writeFileAtomically(tmp / "static/springs.csv", springsCsv(c.statics, rng));
      json s = json::object();
      for (const auto& [n, k] : c.statics.supports) s[n] = k;
      statics["supports_kr"] = s;
    }
    if (c.statics.legs) {
      const double comp = legsCompliance();
      writeFileAtomically(tmp / "static/legs.csv", legsCsv(c.statics, comp, rng));
      statics["legs_sway_stiffness_n_per_m"] = 1.0 / comp;
      statics["nominal_legs_sway_stiffness_n_per_m"] = 1.0 / staticSwayCompliance(c.session.rig);
    }
    truth["static"] = statics;

    json records = json::array();
    auto writeRecord = [&](const std::string& rel, const Eigen::MatrixXd& si, const std::vector<int>& chans, double rate,
                           double pretrigger, acq::ScopeFormat layout) {
      acq::ScopeRecord rec;
      rec.format = layout;
      rec.sampleInterval = 1.0 / rate;
      rec.startTime = -pretrigger;
      json screens = json::object();
      for (std::size_t i = 0; i < chans.size(); ++i) {
        const ChannelSpec& ch = c.session.channels[chans[i]];
        const double vps = ch.sensitivity * acq::parseSensitivityUnit(ch.unit, "channel " + ch.channel).voltsPerSi * ch.sign;
        const Eigen::VectorXd cleanV = si.row(static_cast<Eigen::Index>(i)).transpose() * vps;
        ScreenSettings scr;
        const Eigen::VectorXd v = measureVolts(cleanV, c.noisePercent, c.scope, rng, scr);
        acq::ScopeChannel sc;
        sc.name = ch.channel;
        sc.label = ch.channel;
        sc.unit = "V";
        sc.values.assign(v.data(), v.data() + v.size());
        rec.channels.push_back(std::move(sc));
        screens[ch.channel] = scr.toJson();
      }
      acq::WriterOptions wo;
      wo.precision = 7;
      wo.crlf = layout == acq::ScopeFormat::Rigol;
      writeFileAtomically(tmp / rel, acq::writeScopeCsv(rec, layout, wo));
      records.push_back({{"record", rel}, {"layout", acq::formatName(layout)}, {"rate_hz", rate}, {"screens", screens}});
      if (clean) {
        CleanRecord cr{rel, {}, si, 1.0 / rate, -pretrigger};
        for (int k : chans) cr.channels.push_back(c.session.channels[k].channel);
        clean->push_back(std::move(cr));
      }
    };

    // Impact tests: a half-sine hammer pulse on the hull, force channel included.
    fs::create_directories(tmp / "impact");
    {
      std::vector<int> chans;
      for (int i = 0; i < static_cast<int>(c.session.channels.size()); ++i)
        if (c.session.channels[i].quantity == "force") chans.push_back(i);
      for (const std::string& n : c.impact.channels) {
        const int k = channelIndex(c, n, "impact.channels");
        if (std::find(chans.begin(), chans.end(), k) == chans.end()) chans.push_back(k);
      }
      const double rate = c.scope.impactRateHz;
      for (int r = 0; r < c.impact.records; ++r) {
        const double peak = c.impact.peakForce * (1.0 + 0.1 * rng.uniform(-1.0, 1.0));
        const double dur = c.impact.duration, t0 = preroll(rate) + c.impact.pretrigger;
        auto hammer = [&](double s) {
          const double u = (s - t0) / dur;
          return (u >= 0.0 && u <= 1.0) ? peak * std::sin(std::numbers::pi * u) : 0.0;
        };
        const Eigen::MatrixXd si = simulate(hammer, rate, c.scope.points, chans);
        writeRecord("impact/hit" + twoDigits(r + 1) + ".csv", si, chans, rate, c.impact.pretrigger, c.scope.impactLayout);
      }
    }

    // Shaker tests driven by the excitation files.
    if (c.shaker.records > 0) {
      const auto files = acq::writeExcitationSet(c.shaker.excitation, tmp / "excitation", "force", false);
      const acq::ExcitationOptions& o = c.shaker.excitation;
      const double newtonsPerFs = o.voltsPerFs.value_or(1.0) * o.newtonsPerVolt.value_or(1.0);
      const double rate = c.scope.shakerRateHz, T = 1.0 / rate, h = T / c.oversampling;
      const std::vector<int> chans = allChannels(c);
      fs::create_directories(tmp / "dynamic");
      for (std::size_t r = 0; r < files.size(); ++r) {
        const Eigen::VectorXd& w = files[r].excitation.samples;
        const double start = preroll(rate) + c.shaker.pretrigger, dtWav = 1.0 / o.sampleRateHz;
        const auto n = static_cast<Eigen::Index>(std::ceil((2 * preroll(rate) + c.scope.points * T) / h)) + 2;
        Eigen::VectorXd f(n);
        for (Eigen::Index i = 0; i < n; ++i) {
          const double x = (i * h - start) / dtWav;  // position in WAV samples
          const auto k = static_cast<Eigen::Index>(std::floor(x));
          if (k < 0 || k >= w.size()) {
            f[i] = 0.0;
            continue;
          }
          const double a = x - k, w1 = k + 1 < w.size() ? w[k + 1] : 0.0;
          f[i] = newtonsPerFs * ((1.0 - a) * w[k] + a * w1);  // the generator's linear reconstruction
        }
        const Eigen::MatrixXd si = simulateSampled(f, h, rate, c.scope.points, chans);
        writeRecord("dynamic/F" + twoDigits(static_cast<int>(r) + 1) + ".csv", si, chans, rate, c.shaker.pretrigger,
                    c.scope.shakerLayout);
      }
      truth["excitation"] = {{"newtons_per_fs", newtonsPerFs}, {"drive_start_s", 0.0}};
    }
    truth["records"] = records;

    const json manifest = sessionManifest(c);
    parseSession(manifest, "generated session.json");  // the manifest must read back
    writeFileAtomically(tmp / "session.json", manifest.dump(2) + "\n");

    if (fs::exists(absSession)) fs::remove_all(absSession);
    fs::rename(tmp, absSession);
    fs::create_directories(absTruth.parent_path());
    writeFileAtomically(absTruth, truth.dump(2) + "\n");
    return truth;
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
}


}  // namespace spud::vlab
