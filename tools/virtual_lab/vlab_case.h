#pragma once
// A virtual-lab case: what the truth simulator is asked to produce (the session's nominal
// rig and channel map, the tests, the measurement chain) and the unmodelled effects that
// make the truth differ from the session. Effects are written into truth.json only.
//
// Case file (JSON, every field optional; defaults = defaultCase()):
//   {"name": "...", "seed": 1, "noise_percent": 5,
//    "session": {"rig": {...v1 rig...}, "channels": [...v1 channels...], "interface_height": 0.46},
//    "simulation": {"oversampling": 8, "mesh_refinement": 2},
//    "scope": {"shaker_layout": "tektronix", "impact_layout": "rigol", "shaker_rate_hz": 2000,
//              "impact_rate_hz": 1000, "points": 10000, "fill": [0.6, 0.8], "dc_offset_rms": 0.2},
//    "static": {"springs": true, "legs": true, "transducer_noise_mm": 0.005,
//               "supports": {"A": 550, "B": 584, "C": 574}, "spring_forces_kN": [...],
//               "leg_masses_kg": [1,2,3,4,5], "leg_repeats": 2},
//    "impact": {"records": 3, "peak_force": 40, "duration": 0.002, "pretrigger": 0.5,
//               "channels": ["CH2", "CH7"]},
//    "shaker": {"records": 10, "type": "random", "band": [0, 1000], "samples": 2048, "tail": 4096,
//               "rms_fs": 0.2, "seed": 1, "volts_per_fs": 1.0, "newtons_per_volt": 20.0,
//               "pretrigger": 0.1},
//    "effects": {"leg_hull_joint": {"kr": 1e4}, ...}}   (see effectCatalogue())
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "acquisition/excitation/excitation_options.h"
#include "acquisition/scope/scope_record.h"
#include "core/session/session.h"

namespace spud::vlab {

// --- Unmodelled effects (truth only). Stiffnesses are per physical leg: a combined beam
// of multiplicity m gets m times the value. `legs` empty = every leg.
struct JointEffect {
  double kr = 1.0e4;  // N m/rad
  std::vector<int> legs;
};
struct SensorMassEffect {
  std::vector<LumpedMass> masses;  // added to the truth rig (not in the manifest)
};
struct HullMassEffect {
  double factor = 1.05;  // truth hull mass = manifest mass * factor
};
struct ChannelSkewEffect {
  std::string channel = "CH2";
  double delay = 1.3e-4;  // s, the channel is sampled this much late (fractional samples)
};
struct SensorPositionEffect {
  std::string channel = "CH5";
  double offset = 0.010;  // m, true height = recorded height + offset
};
struct ModalDampingEffect {
  std::vector<ModalRatio> ratios;  // listed modes (1-based)
  double zetaOther = 0.005;        // every other mode
};
struct SupportTranslationEffect {
  double kx = 2.0e5;  // N/m horizontal support stiffness
  std::vector<int> legs;
};
struct SensorDynamicsEffect {
  double gyroHighpassHz = 0.3;   // first-order high-pass of the gyro (0: none)
  double gyroLowpassHz = 800.0;  // first-order low-pass of the gyro (0: none)
  double accelHighpassHz = 0.5;  // first-order high-pass of every accelerometer (0: none)
};
struct SupportFrictionEffect {
  double moment = 0.02;  // N m, Coulomb friction moment at the pivot
  std::vector<int> legs{0};
};

struct Effects {
  std::optional<JointEffect> legSupportJoint, legHullJoint;
  std::optional<SensorMassEffect> sensorMass;
  std::optional<SensorDynamicsEffect> sensorDynamics;
  std::optional<ChannelSkewEffect> channelSkew;
  std::optional<SupportTranslationEffect> supportTranslation;
  std::optional<SupportFrictionEffect> supportFriction;
  std::optional<ModalDampingEffect> modalDamping;
  std::optional<HullMassEffect> hullMass;
  std::optional<SensorPositionEffect> sensorPosition;
  bool any() const;
};

// One entry of the effect catalogue (`spudlab-cli vlab --list-effects --json`).
struct EffectInfo {
  std::string name;
  std::string description;
  nlohmann::json defaults;       // the parameters and their default values
  std::string realisticRange;    // what the lab rig shows
};
const std::vector<EffectInfo>& effectCatalogue();

// --- The rest of the case.
struct ScopeSettings {
  acq::ScopeFormat shakerLayout = acq::ScopeFormat::Tektronix;
  acq::ScopeFormat impactLayout = acq::ScopeFormat::Rigol;
  double shakerRateHz = 2000.0;
  double impactRateHz = 1000.0;
  int points = 10000;
  double fillMin = 0.6, fillMax = 0.8;  // peak-to-peak / screen height
  double dcOffsetRms = 0.2;             // |DC offset| <= this * clean RMS (uniform)
};

struct StaticSettings {
  bool springs = true, legs = true;
  double transducerNoiseMm = 0.005;  // standard deviation of each dial/LVDT reading
  double halfPlateLength = 0.065;    // m
  std::vector<std::pair<std::string, double>> supports{{"A", 550.0}, {"B", 584.0}, {"C", 574.0}};  // truth kr
  std::vector<double> springForcesKn{0.2, 0.4, 0.6, 0.8, 1.0, 1.2};
  std::vector<double> legMassesKg{1, 2, 3, 4, 5};
  int legRepeats = 2;
  double gravity = 9.81;
};

struct ImpactSettings {
  int records = 3;
  double peakForce = 40.0;  // N, half-sine hammer pulse on the hull
  double duration = 0.002;  // s
  double pretrigger = 0.5;  // s before the hit
  std::vector<std::string> channels{"CH2", "CH7"};
};

struct ShakerSettings {
  int records = 10;
  acq::ExcitationOptions excitation;  // seed..seed+records-1
  double pretrigger = 0.1;            // s of record before the drive starts
};

struct VlabCase {
  std::string name = "virtual lab";
  std::uint64_t seed = 1;
  double noisePercent = 0.0;  // additive noise, % of each channel's clean RMS
  Session session;            // nominal rig, channels, identification (what session.json says)
  int oversampling = 8;       // internal steps per scope sample (>= 8)
  int meshRefinement = 2;     // truth elements per session element (>= 2)
  ScopeSettings scope;
  StaticSettings statics;
  ImpactSettings impact;
  ShakerSettings shaker;
  Effects effects;
};

// Limits of a case (memory and run time of the truth simulation), refused with a message.
constexpr int kMaxScopePoints = 10'000'000;  // samples per record and channel
constexpr int kMaxOversampling = 1024;       // internal steps per scope sample
constexpr int kMaxMeshRefinement = 64;       // truth elements per session element

// The default case: labRig1to210() with the interface and the triax/gyro at 0.46 m (the
// substructure's first mode near 448 Hz, inside 200-500 Hz) and the hull mass 8.471 kg
// that puts the complete model's first sway mode at 8.78 Hz; channel map of the lab; no
// noise; no effects; Tektronix shaker records, Rigol impact records.
VlabCase defaultCase();

// Parses a case file (errors name `source` and the field); missing fields keep defaults.
VlabCase parseCase(const nlohmann::json& j, const std::string& source);
VlabCase readCase(const std::string& path);
// The effects as JSON (for truth.json), each with its parameters.
nlohmann::json effectsToJson(const Effects& e);

}  // namespace spud::vlab
