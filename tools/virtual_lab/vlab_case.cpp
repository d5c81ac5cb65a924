#include "tools/virtual_lab/vlab_case.h"

#include <cmath>

#include "core/model/builtin_rigs.h"
#include "core/session/json_fields.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace spud::vlab {
namespace {

using nlohmann::json;

std::vector<int> parseLegs(const json& e, const std::string& src, const std::string& p, std::vector<int> fallback) {
  if (!e.contains("legs")) return fallback;
  std::vector<int> legs;
  for (const json& l : jsonf::array(e, "legs", src, p)) {
    if (!l.is_number_integer() || l.get<int>() < 0) jsonf::fail(src, p + ".legs", "expected leg indices (0, 1, ...)");
    legs.push_back(l.get<int>());
  }
  return legs;
}

// A seed: a whole number in [0, 2^53] (JSON numbers beyond are not exact, and a cast of a
// negative or huge double to uint64 is undefined behaviour).
std::uint64_t seedField(const json& obj, const char* key, std::uint64_t fallback, const std::string& src,
                        const std::string& p) {
  const double v = jsonf::number(obj, key, static_cast<double>(fallback), src, p);
  if (!(v >= 0.0 && v <= 9007199254740992.0) || v != std::floor(v))
    jsonf::fail(src, p.empty() ? key : p + "." + key, "expected a whole number between 0 and 2^53");
  return static_cast<std::uint64_t>(v);
}

// A count with a stated range.
int countField(const json& obj, const char* key, int fallback, int lo, int hi, const std::string& src,
               const std::string& p) {
  const int v = jsonf::integer(obj, key, fallback, src, p);
  if (v < lo || v > hi)
    jsonf::fail(src, p + "." + key,
                "expected " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + std::to_string(v));
  return v;
}

// An array of objects (masses, ratios): anything else is refused before indexing.
const json& objects(const json& arr, const std::string& src, const std::string& p) {
  if (!arr.is_array()) jsonf::fail(src, p, "expected an array, got " + jsonf::typeName(arr));
  for (std::size_t i = 0; i < arr.size(); ++i) jsonf::requireObject(arr[i], src, p + "[" + std::to_string(i) + "]");
  return arr;
}

std::vector<double> numbers(const json& obj, const char* key, const std::string& src, const std::string& p,
                            std::vector<double> fallback) {
  if (!obj.contains(key)) return fallback;
  std::vector<double> v;
  for (const json& x : jsonf::array(obj, key, src, p)) {
    if (!x.is_number()) jsonf::fail(src, p + "." + key, "expected numbers");
    v.push_back(x.get<double>());
  }
  return v;
}

bool enabled(const json& effects, const char* key, const std::string& src) {
  if (!effects.contains(key) || effects[key].is_null()) return false;
  if (effects[key].is_boolean()) return effects[key].get<bool>();
  jsonf::requireObject(effects[key], src, std::string("effects.") + key);
  return jsonf::boolean(effects[key], "enabled", true, src, std::string("effects.") + key);
}

const json& effectBlock(const json& effects, const char* key) {
  static const json empty = json::object();
  return effects[key].is_object() ? effects[key] : empty;
}

acq::ScopeFormat layout(const json& obj, const char* key, acq::ScopeFormat fallback, const std::string& src,
                        const std::string& p) {
  if (!obj.contains(key)) return fallback;
  const acq::ScopeFormat f = acq::parseFormatName(jsonf::string(obj, key, "", src, p), src + ": " + p + "." + key);
  if (f != acq::ScopeFormat::Tektronix && f != acq::ScopeFormat::Rigol && f != acq::ScopeFormat::Plain)
    jsonf::fail(src, p + "." + key, "the virtual lab writes tektronix, rigol or plain records");
  return f;
}

}  // namespace

bool Effects::any() const {
  return legSupportJoint || legHullJoint || sensorMass || sensorDynamics || channelSkew || supportTranslation ||
         supportFriction || modalDamping || hullMass || sensorPosition;
}

const std::vector<EffectInfo>& effectCatalogue() {
  static const std::vector<EffectInfo> list = {
      {"leg_support_joint", "finite rotational stiffness of the bond between each leg and its support plate (in series with the support spring)",
       {{"kr", 1.0e4}, {"legs", json::array()}},
       "1e3-1e5 N m/rad per physical leg; the built legs' static stiffness was ~70% of theory, i.e. ~1e4 N m/rad at both leg ends (12EI/L^3/(1+6EI/(kj L)))"},
      {"leg_hull_joint", "finite rotational stiffness of the bond between each leg top and the hull",
       {{"kr", 1.0e4}, {"legs", json::array()}}, "1e3-1e5 N m/rad per physical leg (~1e4 for the epoxy-bonded tubes)"},
      {"sensor_mass", "sensor, cable and bracket masses and rotary inertias the manifest omits",
       {{"masses", json::array({{{"at", {{"leg", 0}, {"height", 0.286}}}, {"mass", 0.012}, {"rotary_inertia", 0.0}},
                                {{"at", {{"leg", 0}, {"height", 0.143}}}, {"mass", 0.012}, {"rotary_inertia", 0.0}},
                                {{"at", {{"leg", 0}, {"height", 0.46}}}, {"mass", 0.010}, {"rotary_inertia", 2.0e-6}}})}},
       "5-20 g per accelerometer with its cable; 1e-6-1e-5 kg m^2 for the triax/gyro block"},
      {"sensor_dynamics", "gyro first-order high-pass and low-pass (phase lag in band), accelerometer first-order high-pass",
       {{"gyro_highpass_hz", 0.3}, {"gyro_lowpass_hz", 800.0}, {"accel_highpass_hz", 0.5}},
       "ICP accelerometers 0.3-2 Hz high-pass; MEMS gyros 100-2000 Hz bandwidth"},
      {"channel_skew", "a delay on one channel (fractional samples included), as from a multiplexed ADC or a filter group delay",
       {{"channel", "CH2"}, {"delay", 1.3e-4}}, "1e-6-5e-4 s (0.002-1 sample at 2 kS/s)"},
      {"support_translation", "finite horizontal stiffness of the support pivots (the model restrains them)",
       {{"kx", 2.0e5}, {"legs", json::array()}}, "1e5-1e7 N/m per physical support"},
      {"support_friction", "Coulomb friction moment at the support pivot (nonlinear; stick-slip integrator)",
       {{"moment", 0.02}, {"legs", json::array({0})}}, "0.005-0.1 N m for a greased pivot"},
      {"modal_damping", "modal damping ratios that no Rayleigh pair reproduces (zeta per mode)",
       {{"ratios", json::array({{{"mode", 1}, {"zeta", 0.01}}})}, {"zeta_other", 0.005}},
       "0.2-2% per mode, nearly frequency-independent for bolted/bonded aluminium"},
      {"hull_mass", "the hull mass differs from the manifest by a factor", {{"factor", 1.05}},
       "0.95-1.10 (ballast, cables, the shaker's moving mass)"},
      {"sensor_position", "one channel's sensor is mounted at a different height than recorded",
       {{"channel", "CH5"}, {"offset", 0.010}}, "+-2-15 mm"},
  };
  return list;
}

VlabCase defaultCase() {
  VlabCase c;
  Session s = builtinSession("lab-1to210");
  const double hInterface = 0.46;
  s.name = "1:210 jack-up, virtual lab";
  s.rig.hull.mass = 8.471;  // first sway mode of the manifest's model at 8.78 Hz
  for (LumpedMass& m : s.rig.lumpedMasses)
    if (m.label == "triax + gyro") m.at.height = hInterface;
  for (ChannelSpec& ch : s.channels)
    if (!ch.at.isHull() && std::abs(ch.at.height - 0.428) < 1e-9) ch.at.height = hInterface;
  s.identification->substructure.interfaceHeight = hInterface;
  c.session = s;
  acq::ExcitationOptions& o = c.shaker.excitation;
  o.type = acq::SignalType::Random;
  o.band = acq::Band{0.0, 1000.0};
  o.sampleRateHz = 2000.0;
  o.samples = 2048;
  o.tailSamples = 4096;
  o.rmsFs = 0.2;
  o.seed = 1;
  o.voltsPerFs = 1.0;
  o.newtonsPerVolt = 20.0;
  o.count = c.shaker.records;
  return c;
}

VlabCase parseCase(const json& j, const std::string& src) {
  jsonf::requireObject(j, src, "");
  VlabCase c = defaultCase();
  c.name = jsonf::string(j, "name", c.name, src, "");
  c.seed = seedField(j, "seed", c.seed, src, "");
  c.noisePercent = jsonf::number(j, "noise_percent", c.noisePercent, src, "");
  if (c.noisePercent < 0 || c.noisePercent > 100) jsonf::fail(src, "noise_percent", "expected 0-100");

  if (j.contains("session")) {
    const json& s = j["session"];
    jsonf::requireObject(s, src, "session");
    json manifest = json::object();
    manifest["format"] = "spudlab-session/1";
    manifest["rig"] = s.contains("rig") ? s["rig"] : rigToJson(c.session.rig);
    if (s.contains("channels")) manifest["channels"] = s["channels"];
    Session parsed = parseSession(manifest, src + " session");
    c.session.rig = parsed.rig;
    if (s.contains("channels")) c.session.channels = parsed.channels;
    if (s.contains("interface_height"))
      c.session.identification->substructure.interfaceHeight = jsonf::number(s, "interface_height", src, "session");
    c.session.name = jsonf::string(s, "name", c.session.name, src, "session");
  }
  if (j.contains("simulation")) {
    const json& s = j["simulation"];
    c.oversampling = jsonf::integer(s, "oversampling", c.oversampling, src, "simulation");
    c.meshRefinement = jsonf::integer(s, "mesh_refinement", c.meshRefinement, src, "simulation");
    if (c.oversampling > kMaxOversampling)
      jsonf::fail(src, "simulation.oversampling", "must be <= " + std::to_string(kMaxOversampling));
    if (c.meshRefinement > kMaxMeshRefinement)
      jsonf::fail(src, "simulation.mesh_refinement", "must be <= " + std::to_string(kMaxMeshRefinement));
    if (c.oversampling < 8) jsonf::fail(src, "simulation.oversampling", "must be >= 8 (internal step <= 1/8 sample)");
    if (c.meshRefinement < 2) jsonf::fail(src, "simulation.mesh_refinement", "must be >= 2 (finer than the session's mesh)");
  }
  if (j.contains("scope")) {
    const json& s = j["scope"];
    const std::string p = "scope";
    c.scope.shakerLayout = layout(s, "shaker_layout", c.scope.shakerLayout, src, p);
    c.scope.impactLayout = layout(s, "impact_layout", c.scope.impactLayout, src, p);
    c.scope.shakerRateHz = jsonf::number(s, "shaker_rate_hz", c.scope.shakerRateHz, src, p);
    c.scope.impactRateHz = jsonf::number(s, "impact_rate_hz", c.scope.impactRateHz, src, p);
    c.scope.points = jsonf::integer(s, "points", c.scope.points, src, p);
    const auto fill = numbers(s, "fill", src, p, {c.scope.fillMin, c.scope.fillMax});
    if (fill.size() != 2 || !(fill[0] > 0 && fill[0] <= fill[1] && fill[1] <= 1.0))
      jsonf::fail(src, "scope.fill", "expected [min, max] with 0 < min <= max <= 1");
    c.scope.fillMin = fill[0];
    c.scope.fillMax = fill[1];
    c.scope.dcOffsetRms = jsonf::number(s, "dc_offset_rms", c.scope.dcOffsetRms, src, p);
    if (c.scope.points < 64) jsonf::fail(src, "scope.points", "expected at least 64 points");
    if (c.scope.points > kMaxScopePoints)
      jsonf::fail(src, "scope.points", "expected at most " + std::to_string(kMaxScopePoints) + " points per record");
  }
  if (j.contains("static")) {
    const json& s = j["static"];
    const std::string p = "static";
    StaticSettings& st = c.statics;
    st.springs = jsonf::boolean(s, "springs", st.springs, src, p);
    st.legs = jsonf::boolean(s, "legs", st.legs, src, p);
    st.transducerNoiseMm = jsonf::number(s, "transducer_noise_mm", st.transducerNoiseMm, src, p);
    st.halfPlateLength = jsonf::number(s, "half_plate_length", st.halfPlateLength, src, p);
    if (s.contains("supports")) {
      st.supports.clear();
      jsonf::requireObject(s["supports"], src, "static.supports");
      for (const auto& [k, v] : s["supports"].items()) {
        if (!v.is_number() || v.get<double>() <= 0) jsonf::fail(src, "static.supports." + k, "expected a positive kr");
        st.supports.emplace_back(k, v.get<double>());
      }
    }
    st.springForcesKn = numbers(s, "spring_forces_kN", src, p, st.springForcesKn);
    st.legMassesKg = numbers(s, "leg_masses_kg", src, p, st.legMassesKg);
    st.legRepeats = countField(s, "leg_repeats", st.legRepeats, 1, 1000, src, p);
  }
  if (j.contains("impact")) {
    const json& s = j["impact"];
    const std::string p = "impact";
    ImpactSettings& im = c.impact;
    im.records = countField(s, "records", im.records, 0, 1000, src, p);
    im.peakForce = jsonf::number(s, "peak_force", im.peakForce, src, p);
    im.duration = jsonf::number(s, "duration", im.duration, src, p);
    im.pretrigger = jsonf::number(s, "pretrigger", im.pretrigger, src, p);
    if (s.contains("channels")) {
      im.channels.clear();
      for (const json& ch : jsonf::array(s, "channels", src, p)) {
        if (!ch.is_string()) jsonf::fail(src, "impact.channels", "expected channel names, got " + jsonf::typeName(ch));
        im.channels.push_back(ch.get<std::string>());
      }
    }
  }
  if (j.contains("shaker")) {
    const json& s = j["shaker"];
    const std::string p = "shaker";
    ShakerSettings& sh = c.shaker;
    acq::ExcitationOptions& o = sh.excitation;
    sh.records = countField(s, "records", sh.records, 0, 1000, src, p);
    sh.pretrigger = jsonf::number(s, "pretrigger", sh.pretrigger, src, p);
    if (s.contains("type")) o.type = acq::parseSignalType(jsonf::string(s, "type", "", src, p), src + ": shaker.type");
    if (s.contains("band")) {
      const auto b = numbers(s, "band", src, p, {});
      if (b.size() != 2) jsonf::fail(src, "shaker.band", "expected [low, high] in Hz");
      o.band = acq::Band{b[0], b[1]};
    }
    o.samples = jsonf::integer(s, "samples", static_cast<int>(o.samples), src, p);
    if (s.contains("tail")) o.tailSamples = jsonf::integer(s, "tail", 0, src, p);
    if (s.contains("rms_fs")) o.rmsFs = jsonf::number(s, "rms_fs", src, p);
    o.seed = seedField(s, "seed", o.seed, src, p);
    o.voltsPerFs = jsonf::number(s, "volts_per_fs", *o.voltsPerFs, src, p);
    o.newtonsPerVolt = jsonf::number(s, "newtons_per_volt", *o.newtonsPerVolt, src, p);
  }
  c.shaker.excitation.sampleRateHz = c.scope.shakerRateHz;
  c.shaker.excitation.count = c.shaker.records;

  const json effects = j.contains("effects") ? j["effects"] : json::object();
  if (!effects.is_object()) jsonf::fail(src, "effects", "expected an object of effect names");
  for (const auto& [k, v] : effects.items()) {
    bool known = false;
    for (const EffectInfo& e : effectCatalogue()) known = known || e.name == k;
    if (!known) {
      std::string names;
      for (const EffectInfo& e : effectCatalogue()) names += (names.empty() ? "" : ", ") + e.name;
      jsonf::fail(src, "effects." + k, "unknown effect (known: " + names + ")");
    }
  }
  Effects& E = c.effects;
  auto joint = [&](const char* key) {
    const json& b = effectBlock(effects, key);
    JointEffect je;
    je.kr = jsonf::number(b, "kr", je.kr, src, std::string("effects.") + key);
    if (!(je.kr > 0)) jsonf::fail(src, std::string("effects.") + key + ".kr", "expected a positive stiffness");
    je.legs = parseLegs(b, src, std::string("effects.") + key, {});
    return je;
  };
  if (enabled(effects, "leg_support_joint", src)) E.legSupportJoint = joint("leg_support_joint");
  if (enabled(effects, "leg_hull_joint", src)) E.legHullJoint = joint("leg_hull_joint");
  if (enabled(effects, "sensor_mass", src)) {
    const json& b = effectBlock(effects, "sensor_mass");
    SensorMassEffect sm;
    const json masses =
        objects(b.contains("masses") ? b["masses"] : effectCatalogue()[2].defaults["masses"], src, "effects.sensor_mass.masses");
    for (std::size_t i = 0; i < masses.size(); ++i) {
      const std::string p = "effects.sensor_mass.masses[" + std::to_string(i) + "]";
      LumpedMass lm;
      lm.at = parseLocation(jsonf::require(masses[i], "at", src, p), src, p + ".at");
      lm.mass = jsonf::number(masses[i], "mass", 0.0, src, p);
      lm.rotaryInertia = jsonf::number(masses[i], "rotary_inertia", 0.0, src, p);
      lm.label = "unmodelled sensor mass " + std::to_string(i + 1);
      sm.masses.push_back(lm);
    }
    E.sensorMass = sm;
  }
  if (enabled(effects, "sensor_dynamics", src)) {
    const json& b = effectBlock(effects, "sensor_dynamics");
    SensorDynamicsEffect sd;
    const std::string p = "effects.sensor_dynamics";
    sd.gyroHighpassHz = jsonf::number(b, "gyro_highpass_hz", sd.gyroHighpassHz, src, p);
    sd.gyroLowpassHz = jsonf::number(b, "gyro_lowpass_hz", sd.gyroLowpassHz, src, p);
    sd.accelHighpassHz = jsonf::number(b, "accel_highpass_hz", sd.accelHighpassHz, src, p);
    E.sensorDynamics = sd;
  }
  if (enabled(effects, "channel_skew", src)) {
    const json& b = effectBlock(effects, "channel_skew");
    ChannelSkewEffect cs;
    cs.channel = jsonf::string(b, "channel", cs.channel, src, "effects.channel_skew");
    cs.delay = jsonf::number(b, "delay", cs.delay, src, "effects.channel_skew");
    E.channelSkew = cs;
  }
  if (enabled(effects, "support_translation", src)) {
    const json& b = effectBlock(effects, "support_translation");
    SupportTranslationEffect st;
    st.kx = jsonf::number(b, "kx", st.kx, src, "effects.support_translation");
    st.legs = parseLegs(b, src, "effects.support_translation", {});
    if (!(st.kx > 0)) jsonf::fail(src, "effects.support_translation.kx", "expected a positive stiffness");
    E.supportTranslation = st;
  }
  if (enabled(effects, "support_friction", src)) {
    const json& b = effectBlock(effects, "support_friction");
    SupportFrictionEffect sf;
    sf.moment = jsonf::number(b, "moment", sf.moment, src, "effects.support_friction");
    sf.legs = parseLegs(b, src, "effects.support_friction", sf.legs);
    if (!(sf.moment >= 0)) jsonf::fail(src, "effects.support_friction.moment", "expected a moment >= 0");
    E.supportFriction = sf;
  }
  if (enabled(effects, "modal_damping", src)) {
    const json& b = effectBlock(effects, "modal_damping");
    ModalDampingEffect md;
    const json ratios = objects(b.contains("ratios") ? b["ratios"] : effectCatalogue()[7].defaults["ratios"], src,
                                "effects.modal_damping.ratios");
    for (std::size_t i = 0; i < ratios.size(); ++i) {
      const std::string p = "effects.modal_damping.ratios[" + std::to_string(i) + "]";
      md.ratios.push_back({jsonf::integer(ratios[i], "mode", 1, src, p), jsonf::number(ratios[i], "zeta", src, p)});
    }
    md.zetaOther = jsonf::number(b, "zeta_other", md.zetaOther, src, "effects.modal_damping");
    E.modalDamping = md;
  }
  if (enabled(effects, "hull_mass", src)) {
    HullMassEffect hm;
    hm.factor = jsonf::number(effectBlock(effects, "hull_mass"), "factor", hm.factor, src, "effects.hull_mass");
    if (!(hm.factor > 0)) jsonf::fail(src, "effects.hull_mass.factor", "expected a positive factor");
    E.hullMass = hm;
  }
  if (enabled(effects, "sensor_position", src)) {
    const json& b = effectBlock(effects, "sensor_position");
    SensorPositionEffect sp;
    sp.channel = jsonf::string(b, "channel", sp.channel, src, "effects.sensor_position");
    sp.offset = jsonf::number(b, "offset", sp.offset, src, "effects.sensor_position");
    E.sensorPosition = sp;
  }
  return c;
}

VlabCase readCase(const std::string& path) {
  const std::string text = readFile(path);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path, "the file is empty");
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for a number too large for a double (1e400).
    throw InputError(path, std::string("not valid JSON: ") + e.what());
  }
  return parseCase(j, path);
}

json effectsToJson(const Effects& e) {
  json j = json::object();
  if (e.legSupportJoint) j["leg_support_joint"] = {{"kr", e.legSupportJoint->kr}, {"legs", e.legSupportJoint->legs}};
  if (e.legHullJoint) j["leg_hull_joint"] = {{"kr", e.legHullJoint->kr}, {"legs", e.legHullJoint->legs}};
  if (e.sensorMass) {
    json m = json::array();
    for (const LumpedMass& lm : e.sensorMass->masses)
      m.push_back({{"at", locationToJson(lm.at)}, {"mass", lm.mass}, {"rotary_inertia", lm.rotaryInertia}});
    j["sensor_mass"] = {{"masses", m}};
  }
  if (e.sensorDynamics)
    j["sensor_dynamics"] = {{"gyro_highpass_hz", e.sensorDynamics->gyroHighpassHz},
                            {"gyro_lowpass_hz", e.sensorDynamics->gyroLowpassHz},
                            {"accel_highpass_hz", e.sensorDynamics->accelHighpassHz}};
  if (e.channelSkew) j["channel_skew"] = {{"channel", e.channelSkew->channel}, {"delay", e.channelSkew->delay}};
  if (e.supportTranslation) j["support_translation"] = {{"kx", e.supportTranslation->kx}, {"legs", e.supportTranslation->legs}};
  if (e.supportFriction) j["support_friction"] = {{"moment", e.supportFriction->moment}, {"legs", e.supportFriction->legs}};
  if (e.modalDamping) {
    json r = json::array();
    for (const ModalRatio& m : e.modalDamping->ratios) r.push_back({{"mode", m.mode}, {"zeta", m.zeta}});
    j["modal_damping"] = {{"ratios", r}, {"zeta_other", e.modalDamping->zetaOther}};
  }
  if (e.hullMass) j["hull_mass"] = {{"factor", e.hullMass->factor}};
  if (e.sensorPosition) j["sensor_position"] = {{"channel", e.sensorPosition->channel}, {"offset", e.sensorPosition->offset}};
  return j;
}

}  // namespace spud::vlab
