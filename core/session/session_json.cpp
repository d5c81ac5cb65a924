// session.json <-> Session (../shared/spec/session-v1.md).
#include <filesystem>
#include <map>
#include <tuple>

#include "core/session/json_fields.h"
#include "core/session/session.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace spud {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "spudlab-session/1";

void checkFormat(const json& j, const std::string& source) {
  const std::string f = jsonf::requiredString(j, "format", source, "");
  // v1 and its additions v1.x are read; anything else is refused rather than misread.
  if (f != kFormat && f.rfind(std::string(kFormat) + ".", 0) != 0)
    jsonf::fail(source, "format", "unsupported session format '" + f + "' (this SpudLab reads " + kFormat + ")");
}

ChannelSpec parseChannel(const json& c, const std::string& source, const std::string& p) {
  ChannelSpec ch;
  ch.channel = jsonf::requiredString(c, "channel", source, p);
  ch.quantity = jsonf::requiredString(c, "quantity", source, p);
  static const char* known[] = {"force", "acceleration_x", "acceleration_y", "angular_velocity",
                                "angular_acceleration", "displacement_x", "voltage"};
  bool ok = false;
  for (const char* k : known) ok |= ch.quantity == k;
  if (!ok)
    jsonf::fail(source, p + ".quantity",
                "unknown quantity '" + ch.quantity +
                    "' (expected force, acceleration_x, acceleration_y, angular_velocity, angular_acceleration, "
                    "displacement_x or voltage)");
  ch.at = parseLocation(jsonf::require(c, "at", source, p), source, p + ".at");
  ch.sensitivity = jsonf::number(c, "sensitivity", source, p);
  if (ch.sensitivity == 0.0) jsonf::fail(source, p + ".sensitivity", "a sensitivity of 0 cannot be inverted");
  ch.unit = jsonf::requiredString(c, "unit", source, p);
  ch.sign = jsonf::number(c, "sign", 1.0, source, p);
  if (ch.sign != 1.0 && ch.sign != -1.0) jsonf::fail(source, p + ".sign", "expected 1 or -1");
  ch.delay = jsonf::number(c, "delay", 0.0, source, p);
  return ch;
}

std::vector<ChannelSpec> parseChannels(const json& chans, const RigSpec& rig, const std::string& source) {
  std::vector<ChannelSpec> out;
  for (size_t i = 0; i < chans.size(); ++i) {
    const std::string p = "channels[" + std::to_string(i) + "]";
    ChannelSpec c = parseChannel(chans[i], source, p);
    try {
      validateLocation(rig, c.at, p + ".at");
    } catch (const InputError& e) {
      throw InputError(source + ": " + e.where(), std::string(e.what()).substr(e.where().size() + 2));
    }
    for (const ChannelSpec& other : out)
      if (other.channel == c.channel) jsonf::fail(source, p + ".channel", "channel '" + c.channel + "' is mapped twice");
    out.push_back(c);
  }
  return out;
}

IdentificationSpec parseIdentification(const json& id, const RigSpec& rig, const std::string& source) {
  const std::string p = "identification";
  IdentificationSpec spec;
  const json& sub = jsonf::require(id, "substructure", source, p);
  spec.substructure.leg = jsonf::integer(sub, "leg", 0, source, p + ".substructure");
  spec.substructure.interfaceHeight = jsonf::number(sub, "interface_height", source, p + ".substructure");
  if (spec.substructure.leg < 0 || spec.substructure.leg >= static_cast<int>(rig.legs.size()))
    jsonf::fail(source, p + ".substructure.leg", "leg " + std::to_string(spec.substructure.leg) + " does not exist");
  const double L = rig.legs[spec.substructure.leg].length;
  if (!(spec.substructure.interfaceHeight > 0.0 && spec.substructure.interfaceHeight <= L))
    jsonf::fail(source, p + ".substructure.interface_height", "must lie on the leg, between 0 and " + std::to_string(L) + " m");
  if (id.contains("unknowns")) {
    const json& u = id["unknowns"];
    jsonf::requireObject(u, source, p + ".unknowns");
    for (auto it = u.begin(); it != u.end(); ++it) {
      const std::string up = p + ".unknowns." + it.key();
      UnknownBounds b{it.key(), jsonf::number(it.value(), "min", source, up), jsonf::number(it.value(), "max", source, up)};
      if (!(b.min < b.max)) jsonf::fail(source, up, "min must be below max");
      spec.unknowns.push_back(b);
    }
  }
  // [a, b] with 0 <= a < b, or a failure naming the field.
  auto orderedPair = [&](const json& v, const std::string& field, const char* shape, const char* order) {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) jsonf::fail(source, field, shape);
    const std::pair<double, double> out{v[0].get<double>(), v[1].get<double>()};
    if (!(out.first >= 0.0 && out.second > out.first)) jsonf::fail(source, field, order);
    return out;
  };
  std::tie(spec.bandLowHz, spec.bandHighHz) = orderedPair(jsonf::require(id, "band_hz", source, p), p + ".band_hz",
                                                          "expected [low, high] in Hz", "expected 0 <= low < high");
  spec.samples = jsonf::integer(id, "samples", 4096, source, p);
  if (spec.samples < 16) jsonf::fail(source, p + ".samples", "at least 16 samples are needed");
  spec.skipSeconds = jsonf::number(id, "skip_seconds", 0.0, source, p);
  if (spec.skipSeconds < 0.0) jsonf::fail(source, p + ".skip_seconds", "must not be negative");
  if (id.contains("noise_window_s"))
    std::tie(spec.noiseBeginSeconds, spec.noiseEndSeconds) =
        orderedPair(id["noise_window_s"], p + ".noise_window_s", "expected [begin, end] in seconds from the record's first sample",
                    "expected 0 <= begin < end");
  return spec;
}

// The objects of the manifest's array `array`, by their string field `key` (the entries an
// edited list is merged into, so that each keeps its unknown fields).
std::map<std::string, json> entriesByKey(const json& manifest, const char* array, const char* key) {
  std::map<std::string, json> out;
  if (manifest.contains(array) && manifest[array].is_array())
    for (const json& e : manifest[array])
      if (e.is_object() && e.contains(key) && e[key].is_string()) out[e[key].get<std::string>()] = e;
  return out;
}

}  // namespace

json identificationToJson(const IdentificationSpec& id) {
  json unknowns = json::object();
  for (const UnknownBounds& u : id.unknowns) unknowns[u.name] = {{"min", u.min}, {"max", u.max}};
  json out{{"substructure", {{"leg", id.substructure.leg}, {"interface_height", id.substructure.interfaceHeight}}},
            {"unknowns", unknowns},
            {"band_hz", {id.bandLowHz, id.bandHighHz}},
            {"samples", id.samples},
            {"skip_seconds", id.skipSeconds}};
  if (id.hasNoiseWindow()) out["noise_window_s"] = {id.noiseBeginSeconds, id.noiseEndSeconds};
  return out;
}

void validateDynamicTests(const Session& s) {
  for (size_t i = 0; i < s.dynamicTests.size(); ++i) {
    const DynamicTestSpec& t = s.dynamicTests[i];
    std::string p = "dynamic_tests[";
    p += std::to_string(i);
    p += "]";
    if (t.label.empty()) throw InputError(p + ".label", "every shaker record needs a label");
    for (size_t k = 0; k < i; ++k)
      if (s.dynamicTests[k].label == t.label) throw InputError(p + ".label", "label '" + t.label + "' is used twice");
    if (!fs::is_regular_file(s.resolve(t.record, p + ".record")))
      throw InputError(p + ".record", "no file '" + t.record + "' in the session folder");
    if (!t.excitation.empty() && !fs::is_regular_file(s.resolve(t.excitation, p + ".excitation")))
      throw InputError(p + ".excitation", "no file '" + t.excitation + "' in the session folder");
  }
}

void validateImpactTests(const Session& s) {
  for (size_t i = 0; i < s.impactTests.size(); ++i) {
    const ImpactTestSpec& t = s.impactTests[i];
    std::string p = "impact_tests[";
    p += std::to_string(i);
    p += "]";
    if (!fs::is_regular_file(s.resolve(t.record, p + ".record")))
      throw InputError(p + ".record", "no file '" + t.record + "' in the session folder");
    for (size_t c = 0; c < t.channels.size(); ++c) {
      if (t.channels[c].empty()) throw InputError(p + ".channels", "a channel name is empty");
      for (size_t k = 0; k < c; ++k)
        if (t.channels[k] == t.channels[c]) throw InputError(p + ".channels", "channel '" + t.channels[c] + "' is named twice");
    }
  }
}

void validateIdentification(const IdentificationSpec& id, const RigSpec& rig) {
  parseIdentification(identificationToJson(id), rig, "identification settings");  // the reader's checks
}

json channelToJson(const ChannelSpec& c) {
  json j{{"channel", c.channel}, {"quantity", c.quantity}, {"at", locationToJson(c.at)}, {"sensitivity", c.sensitivity},
         {"unit", c.unit}};
  if (c.sign != 1.0) j["sign"] = c.sign;
  if (c.delay != 0.0) j["delay"] = c.delay;
  return j;
}

void validateChannelMap(const std::vector<ChannelSpec>& channels, const RigSpec& rig) {
  json j = json::array();
  for (const ChannelSpec& c : channels) j.push_back(channelToJson(c));
  parseChannels(j, rig, "channel map");  // the very checks of a session file
}

fs::path Session::resolve(const std::string& relative, const std::string& field) const {
  const fs::path rel(relative);
  if (relative.empty()) throw InputError(field, "empty path");
  if (rel.is_absolute()) throw InputError(field, "absolute path '" + relative + "' refused: paths are relative to the session folder");
  for (const auto& part : rel)
    if (part == "..") throw InputError(field, "path '" + relative + "' refused: it leaves the session folder");
  return folder / rel;
}

Session parseSession(const json& j, const std::string& source) {
  jsonf::requireObject(j, source, "");
  checkFormat(j, source);
  Session s;
  s.raw = j;
  s.name = jsonf::string(j, "name", "", source, "");
  s.rig = parseRig(jsonf::require(j, "rig", source, ""), source);

  s.channels = parseChannels(jsonf::array(j, "channels", source, ""), s.rig, source);

  if (j.contains("static_tests") && !j["static_tests"].is_null()) {
    const json& st = j["static_tests"];
    if (st.contains("springs") && !st["springs"].is_null()) {
      s.staticTests.springsFile = jsonf::requiredString(st["springs"], "file", source, "static_tests.springs");
      s.staticTests.halfPlateLength = jsonf::number(st["springs"], "half_plate_length", 0.065, source, "static_tests.springs");
    }
    if (st.contains("legs") && !st["legs"].is_null()) {
      s.staticTests.legsFile = jsonf::requiredString(st["legs"], "file", source, "static_tests.legs");
      s.staticTests.gravity = jsonf::number(st["legs"], "gravity", 9.81, source, "static_tests.legs");
    }
  }
  const json& impacts = jsonf::array(j, "impact_tests", source, "");
  for (size_t i = 0; i < impacts.size(); ++i) {
    const std::string p = "impact_tests[" + std::to_string(i) + "]";
    ImpactTestSpec t;
    t.record = jsonf::requiredString(impacts[i], "record", source, p);
    for (const json& c : jsonf::array(impacts[i], "channels", source, p)) {
      if (!c.is_string()) jsonf::fail(source, p + ".channels", "expected channel names");
      t.channels.push_back(c.get<std::string>());
    }
    s.impactTests.push_back(t);
  }
  if (j.contains("identification") && !j["identification"].is_null())
    s.identification = parseIdentification(j["identification"], s.rig, source);
  const json& dyn = jsonf::array(j, "dynamic_tests", source, "");
  for (size_t i = 0; i < dyn.size(); ++i) {
    const std::string p = "dynamic_tests[" + std::to_string(i) + "]";
    DynamicTestSpec t;
    t.excitation = jsonf::string(dyn[i], "excitation", "", source, p);
    t.record = jsonf::requiredString(dyn[i], "record", source, p);
    t.label = jsonf::string(dyn[i], "label", "F" + std::to_string(i + 1), source, p);
    s.dynamicTests.push_back(t);
  }
  return s;
}

Session readSession(const fs::path& folderOrManifest) {
  fs::path manifest = folderOrManifest;
  if (fs::is_directory(manifest)) manifest /= "session.json";
  if (!fs::exists(manifest)) throw InputError(manifest.string(), "no session manifest here (expected session.json)");
  const std::string text = readFile(manifest);
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(manifest.string(), "the file is empty");
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for a number too large for a double (1e400).
    throw InputError(manifest.string(), std::string("not valid JSON: ") + e.what());
  }
  Session s = parseSession(j, manifest.string());
  s.folder = manifest.parent_path();
  // Every file the manifest names must stay inside the folder.
  for (size_t i = 0; i < s.impactTests.size(); ++i) s.resolve(s.impactTests[i].record, manifest.string() + ": impact_tests[" + std::to_string(i) + "].record");
  for (size_t i = 0; i < s.dynamicTests.size(); ++i) {
    s.resolve(s.dynamicTests[i].record, manifest.string() + ": dynamic_tests[" + std::to_string(i) + "].record");
    if (!s.dynamicTests[i].excitation.empty())
      s.resolve(s.dynamicTests[i].excitation, manifest.string() + ": dynamic_tests[" + std::to_string(i) + "].excitation");
  }
  if (s.staticTests.springsFile) s.resolve(*s.staticTests.springsFile, manifest.string() + ": static_tests.springs.file");
  if (s.staticTests.legsFile) s.resolve(*s.staticTests.legsFile, manifest.string() + ": static_tests.legs.file");
  return s;
}

json sessionToJson(const Session& s) {
  json j = s.raw.is_object() ? s.raw : json::object();
  j["format"] = kFormat;
  if (!s.name.empty()) j["name"] = s.name;
  // The rig is the part SpudLab edits; merge so that unknown rig fields survive.
  json rig = j.contains("rig") && j["rig"].is_object() ? j["rig"] : json::object();
  rig.update(rigToJson(s.rig));
  j["rig"] = rig;
  // Channels edited here replace the file's; each keeps the unknown fields of the file's
  // entry with its name (another tool's calibration date, a comment).
  const std::map<std::string, json> old = entriesByKey(j, "channels", "channel");
  json channels = json::array();
  for (const ChannelSpec& ch : s.channels) {
    const auto it = old.find(ch.channel);
    json c = it != old.end() ? it->second : json::object();
    c.erase("sign");
    c.erase("delay");
    c.update(channelToJson(ch));
    channels.push_back(std::move(c));
  }
  j["channels"] = std::move(channels);
  // Shaker records: each keeps the unknown fields of the file's entry for the same record.
  const std::map<std::string, json> oldDyn = entriesByKey(j, "dynamic_tests", "record");
  json dynamic = json::array();
  for (const DynamicTestSpec& t : s.dynamicTests) {
    const auto it = oldDyn.find(t.record);
    json d = it != oldDyn.end() ? it->second : json::object();
    d.erase("excitation");
    d["record"] = t.record;
    d["label"] = t.label;
    if (!t.excitation.empty()) d["excitation"] = t.excitation;
    dynamic.push_back(std::move(d));
  }
  j["dynamic_tests"] = std::move(dynamic);
  // Hammer records, merged the same way.
  const std::map<std::string, json> oldImpact = entriesByKey(j, "impact_tests", "record");
  json impacts = json::array();
  for (const ImpactTestSpec& t : s.impactTests) {
    const auto it = oldImpact.find(t.record);
    json d = it != oldImpact.end() ? it->second : json::object();
    d["record"] = t.record;
    d["channels"] = t.channels;
    impacts.push_back(std::move(d));
  }
  if (!impacts.empty() || j.contains("impact_tests")) j["impact_tests"] = std::move(impacts);
  if (s.identification) {
    json id = j.contains("identification") && j["identification"].is_object() ? j["identification"] : json::object();
    id.update(identificationToJson(*s.identification));  // fields SpudLab does not know stay
    j["identification"] = std::move(id);
  }
  return j;
}

void writeSession(const Session& s, const fs::path& folder) {
  const json j = sessionToJson(s);
  fs::create_directories(folder);
  writeFileAtomically(folder / "session.json", j.dump(2) + "\n");
}

}  // namespace spud
