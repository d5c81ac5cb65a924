#include "calibration/model/rig_parameters.h"

#include <cmath>
#include <set>
#include <sstream>

#include "core/util/error.h"

namespace spud::cal {

namespace {

struct Info {
  RigParameter p;
  const char* name;
  const char* unit;
};

constexpr Info kInfo[] = {{RigParameter::LegEIScale, "leg_EI_scale", "1"},
                          {RigParameter::JointKr, "joint_kr", "N m/rad"},
                          {RigParameter::JointHullKr, "joint_hull_kr", "N m/rad"},
                          {RigParameter::JointSupportKr, "joint_support_kr", "N m/rad"},
                          {RigParameter::HullMass, "hull_mass", "kg"},
                          {RigParameter::SupportKr, "support_kr", "N m/rad"},
                          {RigParameter::SupportKrScale, "support_kr_scale", "1"}};

const Info& info(RigParameter p) {
  for (const Info& i : kInfo)
    if (i.p == p) return i;
  throw Error("unknown rig parameter");
}

std::string legField(int i, const char* rest) { return "rig.legs[" + std::to_string(i) + "]." + rest; }

// Geometric mean of the finite joint stiffnesses per physical leg at the chosen ends;
// 6 EI / L of the first leg when every one of them is rigid.
double jointStart(const RigSpec& rig, bool hull, bool support) {
  double logSum = 0.0;
  int n = 0;
  for (const LegSpec& l : rig.legs) {
    for (const auto* k : {hull ? &l.joints.hullKr : nullptr, support ? &l.joints.supportKr : nullptr}) {
      if (!k || !*k) continue;
      if (!(**k > 0.0)) continue;  // a free joint (0) has no logarithm; start elsewhere
      logSum += std::log(**k / l.multiplicity);
      ++n;
    }
  }
  if (n > 0) return std::exp(logSum / n);
  const LegSpec& l = rig.legs.front();
  return 6.0 * l.E * l.I / l.length;
}

}  // namespace

const char* toString(RigParameter p) { return info(p).name; }
const char* unitOf(RigParameter p) { return info(p).unit; }

std::vector<std::string> rigParameterNames() {
  std::vector<std::string> v;
  for (const Info& i : kInfo) v.push_back(i.name);
  return v;
}

std::vector<RigParameter> parseRigParameters(const std::string& list, const std::string& where) {
  std::vector<RigParameter> out;
  std::set<RigParameter> seen;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');) {
    while (!item.empty() && item.front() == ' ') item.erase(item.begin());
    while (!item.empty() && item.back() == ' ') item.pop_back();
    if (item.empty()) continue;
    const Info* found = nullptr;
    for (const Info& i : kInfo)
      if (item == i.name) found = &i;
    if (!found) {
      std::string known;
      for (const Info& i : kInfo) known += (known.empty() ? "" : ", ") + std::string(i.name);
      throw InputError(where, "unknown parameter '" + item + "' (known: " + known + ")");
    }
    if (!seen.insert(found->p).second) throw InputError(where, "parameter '" + item + "' is listed twice");
    out.push_back(found->p);
  }
  if (out.empty()) throw InputError(where, "no parameter to calibrate");
  auto both = [&](RigParameter a, RigParameter b) {
    if (seen.count(a) && seen.count(b))
      throw InputError(where, std::string(toString(a)) + " and " + toString(b) +
                                  " set the same springs; calibrate one of them");
  };
  both(RigParameter::JointKr, RigParameter::JointHullKr);
  both(RigParameter::JointKr, RigParameter::JointSupportKr);
  both(RigParameter::SupportKr, RigParameter::SupportKrScale);
  return out;
}

double parameterValue(const RigSpec& rig, RigParameter p, const ParameterContext& c) {
  switch (p) {
    case RigParameter::LegEIScale:
    case RigParameter::SupportKrScale:
      return 1.0;
    case RigParameter::JointKr:
      return jointStart(rig, true, true);
    case RigParameter::JointHullKr:
      return jointStart(rig, true, false);
    case RigParameter::JointSupportKr:
      return jointStart(rig, false, true);
    case RigParameter::HullMass:
      if (!(rig.hull.mass > 0.0)) throw InputError("rig.hull.mass", "hull_mass needs a positive starting mass");
      return rig.hull.mass;
    case RigParameter::SupportKr: {
      if (c.supportLeg < 0 || c.supportLeg >= static_cast<int>(rig.legs.size()))
        throw InputError("support leg", "leg " + std::to_string(c.supportLeg) + " is not on the rig (" +
                                            std::to_string(rig.legs.size()) + " legs)");
      const auto& kr = rig.legs[static_cast<std::size_t>(c.supportLeg)].support.kr;
      if (!kr) throw InputError(legField(c.supportLeg, "support.kr"), "the support is rigid (null): support_kr has no finite value to calibrate");
      if (!(*kr > 0.0)) throw InputError(legField(c.supportLeg, "support.kr"), "support_kr needs a positive starting value");
      return *kr;
    }
  }
  throw Error("unknown rig parameter");
}

RigSpec applyParameters(const RigSpec& base, const std::vector<RigParameter>& ps, const std::vector<double>& values,
                        const ParameterContext& c) {
  if (ps.size() != values.size()) throw Error("applyParameters: parameter and value counts differ");
  RigSpec r = base;
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const double v = values[k];
    switch (ps[k]) {
      case RigParameter::LegEIScale:
        for (LegSpec& l : r.legs) l.I *= v;
        break;
      case RigParameter::JointKr:
        for (LegSpec& l : r.legs) l.joints.hullKr = l.joints.supportKr = v * l.multiplicity;
        break;
      case RigParameter::JointHullKr:
        for (LegSpec& l : r.legs) l.joints.hullKr = v * l.multiplicity;
        break;
      case RigParameter::JointSupportKr:
        for (LegSpec& l : r.legs) l.joints.supportKr = v * l.multiplicity;
        break;
      case RigParameter::HullMass:
        r.hull.mass = v;
        break;
      case RigParameter::SupportKr:
        parameterValue(base, ps[k], c);  // validates the leg and the starting value
        r.legs[static_cast<std::size_t>(c.supportLeg)].support.kr = v;
        break;
      case RigParameter::SupportKrScale:
        for (LegSpec& l : r.legs)
          if (l.support.kr) l.support.kr = *l.support.kr * v;
        break;
    }
  }
  return r;
}

}  // namespace spud::cal
