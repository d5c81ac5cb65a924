// The session's `rig` block <-> RigSpec (session-v1.md, plus v1.x additions: hull.elements,
// rig.gravity, rig.water, legs[].hydro, damping.ratios for modal damping).
#include <cmath>
#include <cstdint>

#include "core/session/json_fields.h"
#include "core/session/session.h"
#include "core/util/error.h"

namespace spud {

using nlohmann::json;

Location parseLocation(const json& j, const std::string& source, const std::string& path) {
  if (j.is_string()) {
    if (j.get<std::string>() == "hull") return Location::hull();
    jsonf::fail(source, path, "expected \"hull\" or {\"leg\": i, \"height\": h}, got \"" + j.get<std::string>() + "\"");
  }
  if (!j.is_object()) jsonf::fail(source, path, "expected \"hull\" or {\"leg\": i, \"height\": h}, got " + jsonf::typeName(j));
  const json& leg = jsonf::require(j, "leg", source, path);
  if (!leg.is_number_integer() || leg.get<std::int64_t>() < 0 || leg.get<std::int64_t>() > 1000000)
    jsonf::fail(source, path + ".leg", "expected a leg index (0, 1, ...)");
  return Location::onLeg(leg.get<int>(), jsonf::number(j, "height", source, path));
}

json locationToJson(const Location& l) {
  if (l.isHull()) return "hull";
  return json{{"leg", l.leg}, {"height", l.height}};
}

static json optionalNumber(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

RigSpec parseRig(const json& j, const std::string& source) {
  const std::string p = "rig";
  jsonf::requireObject(j, source, p);
  RigSpec rig;
  rig.name = jsonf::string(j, "name", "", source, p);
  const json& legs = jsonf::array(j, "legs", source, p);
  if (legs.empty()) jsonf::fail(source, "rig.legs", "the rig needs at least one leg");
  for (size_t i = 0; i < legs.size(); ++i) {
    const std::string lp = "rig.legs[" + std::to_string(i) + "]";
    const json& lj = legs[i];
    jsonf::requireObject(lj, source, lp);
    LegSpec l;
    l.id = jsonf::string(lj, "id", "leg" + std::to_string(i), source, lp);
    l.x = jsonf::number(lj, "x", source, lp);
    l.length = jsonf::number(lj, "length", source, lp);
    l.multiplicity = jsonf::integer(lj, "multiplicity", 1, source, lp);
    l.E = jsonf::number(lj, "E", source, lp);
    l.I = jsonf::number(lj, "I", source, lp);
    l.A = jsonf::number(lj, "A", source, lp);
    l.density = jsonf::number(lj, "density", source, lp);
    if (lj.contains("support") && !lj["support"].is_null()) {
      const json& s = lj["support"];
      const std::string sp = lp + ".support";
      l.support.kx = jsonf::numberOrNull(s, "kx", source, sp);
      l.support.ky = jsonf::numberOrNull(s, "ky", source, sp);
      l.support.kr = jsonf::numberOrNull(s, "kr", source, sp);
      l.support.name = jsonf::string(s, "name", "", source, sp);
    }
    if (lj.contains("joints") && !lj["joints"].is_null()) {
      const std::string jp = lp + ".joints";
      l.joints.hullKr = jsonf::numberOrNull(lj["joints"], "hull_kr", source, jp);
      l.joints.supportKr = jsonf::numberOrNull(lj["joints"], "support_kr", source, jp);
    }
    if (lj.contains("hydro") && !lj["hydro"].is_null()) {
      const std::string hp = lp + ".hydro";
      HydroSpec h;
      h.De = jsonf::number(lj["hydro"], "De", source, hp);
      h.Ae = jsonf::number(lj["hydro"], "Ae", source, hp);
      h.Cd = jsonf::number(lj["hydro"], "Cd", source, hp);
      h.Cm = jsonf::number(lj["hydro"], "Cm", source, hp);
      l.hydro = h;
    }
    rig.legs.push_back(l);
  }
  const json& h = jsonf::require(j, "hull", source, p);
  rig.hull.mass = jsonf::number(h, "mass", source, "rig.hull");
  rig.hull.rotaryInertia = jsonf::number(h, "rotary_inertia", 0.0, source, "rig.hull");
  rig.hull.rigid = jsonf::boolean(h, "rigid", true, source, "rig.hull");
  if (!rig.hull.rigid) {
    rig.hull.E = jsonf::number(h, "E", source, "rig.hull");
    rig.hull.I = jsonf::number(h, "I", source, "rig.hull");
    rig.hull.A = jsonf::number(h, "A", source, "rig.hull");
    rig.hull.elements = jsonf::integer(h, "elements", 4, source, "rig.hull");
  }
  const json& lms = jsonf::array(j, "lumped_masses", source, p);
  for (size_t i = 0; i < lms.size(); ++i) {
    const std::string mp = "rig.lumped_masses[" + std::to_string(i) + "]";
    LumpedMass m;
    m.at = parseLocation(jsonf::require(lms[i], "at", source, mp), source, mp + ".at");
    m.mass = jsonf::number(lms[i], "mass", source, mp);
    m.rotaryInertia = jsonf::number(lms[i], "rotary_inertia", 0.0, source, mp);
    m.label = jsonf::string(lms[i], "label", "", source, mp);
    rig.lumpedMasses.push_back(m);
  }
  if (j.contains("damping") && !j["damping"].is_null()) {
    const json& d = j["damping"];
    const std::string dp = "rig.damping";
    const std::string type = jsonf::requiredString(d, "type", source, dp);
    if (type == "rayleigh") {
      rig.damping.type = DampingSpec::Type::Rayleigh;
      rig.damping.alpha = jsonf::number(d, "alpha", source, dp);
      rig.damping.beta = jsonf::number(d, "beta", source, dp);
    } else if (type == "modal") {
      rig.damping.type = DampingSpec::Type::Modal;
      const json& rs = jsonf::array(d, "ratios", source, dp);
      if (rs.empty()) jsonf::fail(source, dp + ".ratios", "modal damping needs at least one {\"mode\", \"zeta\"}");
      for (size_t i = 0; i < rs.size(); ++i) {
        const std::string rp = dp + ".ratios[" + std::to_string(i) + "]";
        rig.damping.ratios.push_back({jsonf::integer(rs[i], "mode", 0, source, rp), jsonf::number(rs[i], "zeta", source, rp)});
      }
    } else if (type == "none") {
      rig.damping.type = DampingSpec::Type::None;
    } else {
      jsonf::fail(source, dp + ".type", "expected \"rayleigh\", \"modal\" or \"none\", got \"" + type + "\"");
    }
  }
  rig.geometricStiffness = jsonf::boolean(j, "geometric_stiffness", false, source, p);
  rig.maxElementLength = jsonf::number(j, "max_element_length", 0.02, source, p);
  rig.gravity = jsonf::number(j, "gravity", 9.81, source, p);
  if (j.contains("water") && !j["water"].is_null()) {
    WaterSpec w;
    w.depth = jsonf::number(j["water"], "depth", source, "rig.water");
    w.density = jsonf::number(j["water"], "density", 1025.0, source, "rig.water");
    rig.water = w;
  }
  try {
    validateRig(rig);
  } catch (const InputError& e) {
    throw InputError(source.empty() ? e.where() : source + ": " + e.where(),
                     std::string(e.what()).substr(e.where().size() + 2));
  }
  return rig;
}

json rigToJson(const RigSpec& rig) {
  json legs = json::array();
  for (const LegSpec& l : rig.legs) {
    json lj{{"id", l.id},
            {"x", l.x},
            {"length", l.length},
            {"multiplicity", l.multiplicity},
            {"E", l.E},
            {"I", l.I},
            {"A", l.A},
            {"density", l.density},
            {"support",
             {{"kr", optionalNumber(l.support.kr)},
              {"kx", optionalNumber(l.support.kx)},
              {"ky", optionalNumber(l.support.ky)},
              {"name", l.support.name}}},
            {"joints", {{"hull_kr", optionalNumber(l.joints.hullKr)}, {"support_kr", optionalNumber(l.joints.supportKr)}}}};
    if (l.hydro) lj["hydro"] = {{"De", l.hydro->De}, {"Ae", l.hydro->Ae}, {"Cd", l.hydro->Cd}, {"Cm", l.hydro->Cm}};
    legs.push_back(lj);
  }
  json hull{{"mass", rig.hull.mass}, {"rotary_inertia", rig.hull.rotaryInertia}, {"rigid", rig.hull.rigid}};
  if (!rig.hull.rigid) {
    hull["E"] = rig.hull.E;
    hull["I"] = rig.hull.I;
    hull["A"] = rig.hull.A;
    hull["elements"] = rig.hull.elements;
  }
  json masses = json::array();
  for (const LumpedMass& m : rig.lumpedMasses)
    masses.push_back({{"at", locationToJson(m.at)}, {"mass", m.mass}, {"rotary_inertia", m.rotaryInertia}, {"label", m.label}});
  json damping;
  switch (rig.damping.type) {
    case DampingSpec::Type::Rayleigh:
      damping = {{"type", "rayleigh"}, {"alpha", rig.damping.alpha}, {"beta", rig.damping.beta}};
      break;
    case DampingSpec::Type::Modal: {
      json rs = json::array();
      for (const ModalRatio& r : rig.damping.ratios) rs.push_back({{"mode", r.mode}, {"zeta", r.zeta}});
      damping = {{"type", "modal"}, {"ratios", rs}};
      break;
    }
    case DampingSpec::Type::None:
      damping = {{"type", "none"}};
      break;
  }
  json j{{"legs", legs},
         {"hull", hull},
         {"lumped_masses", masses},
         {"damping", damping},
         {"geometric_stiffness", rig.geometricStiffness},
         {"max_element_length", rig.maxElementLength},
         {"gravity", rig.gravity}};
  if (!rig.name.empty()) j["name"] = rig.name;
  if (rig.water) j["water"] = {{"depth", rig.water->depth}, {"density", rig.water->density}};
  return j;
}

}  // namespace spud
