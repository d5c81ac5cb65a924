#pragma once
// The rig parameters model calibration can update, how each is read from and written to
// a RigSpec, and the parsing of a `--parameters` list. Every parameter is positive and
// is fitted as its logarithm, so that the sensitivities of different units compare
// (d residual / d ln p is the effect of a relative change).
//
//   leg_EI_scale      factor on the bending stiffness (I) of every leg, relative to the
//                     rig the calibration starts from (1 = unchanged)
//   joint_kr          one joint stiffness per physical leg, N m/rad, at both ends (leg to
//                     hull and leg to support plate) of every leg; the in-plane beam of
//                     multiplicity m gets m times it
//   joint_hull_kr     the same, leg-to-hull joints only
//   joint_support_kr  the same, leg-to-support-plate joints only
//   hull_mass         kg
//   support_kr        the rotational spring of one support (legs[support leg].support.kr,
//                     N m/rad, the combined value for a combined leg)
//   support_kr_scale  factor on every support's rotational spring
#include <map>
#include <string>
#include <vector>

#include "core/model/rig.h"

namespace spud::cal {

enum class RigParameter { LegEIScale, JointKr, JointHullKr, JointSupportKr, HullMass, SupportKr, SupportKrScale };

const char* toString(RigParameter p);
const char* unitOf(RigParameter p);
std::vector<std::string> rigParameterNames();

// "leg_EI_scale,joint_kr" -> parameters, in the order given. Throws spud::InputError(where,
// ...) for an empty list, an unknown or repeated name, or two names that set the same
// spring (joint_kr with joint_hull_kr or joint_support_kr; support_kr with
// support_kr_scale).
std::vector<RigParameter> parseRigParameters(const std::string& list, const std::string& where);

struct ParameterContext {
  int supportLeg = 0;  // the leg whose support support_kr is
};

// The parameter's value in `rig` (scales: 1). A joint that is rigid (null) in the rig
// has no finite value: the start is then 6 EI / L of the first leg (per physical leg),
// the stiffness at which the joint halves a clamped-guided leg's sway stiffness. Throws
// spud::InputError naming the rig field when the value is not a positive number (a rigid
// or free support for support_kr, joints of different stiffness for joint_kr, ...).
double parameterValue(const RigSpec& rig, RigParameter p, const ParameterContext& c);

// `base` with the parameters set to `values` (scales relative to `base`).
RigSpec applyParameters(const RigSpec& base, const std::vector<RigParameter>& ps, const std::vector<double>& values,
                        const ParameterContext& c);

}  // namespace spud::cal
