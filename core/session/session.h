#pragma once
// A test-campaign session (../shared/spec/session-v1.md): the manifest in memory.
// Unknown fields are kept in `raw` so that a read-modify-write keeps what other tools
// wrote.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/model/rig.h"

namespace spud {

// One oscilloscope channel and the sensor behind it.
struct ChannelSpec {
  std::string channel;     // "CH1".. as the importer names columns
  std::string quantity;    // force, acceleration_x, acceleration_y, angular_velocity, ...
  Location at;             // hull or {leg, height}
  double sensitivity = 0;  // in `unit`
  std::string unit;        // "mV/g", "mV/N", ...
  double sign = 1.0;       // -1 for a sensor mounted backwards
  double delay = 0.0;      // s, known channel delay
};

struct SubstructureSpec {
  int leg = 0;
  double interfaceHeight = 0.0;  // m above the pivot
};

struct UnknownBounds {
  std::string name;  // support_kr, alpha, beta, ...
  double min = 0.0, max = 0.0;
};

struct IdentificationSpec {
  SubstructureSpec substructure;
  std::vector<UnknownBounds> unknowns;
  double bandLowHz = 0.0, bandHighHz = 0.0;
  int samples = 4096;
  double skipSeconds = 0.0;
  // Addition to v1, `noise_window_s: [begin, end]`: a stretch of every shaker record with
  // the shaker off, in seconds from the record's first sample (as skip_seconds), that
  // measures each channel's noise floor for the frequency domain's noise compensation.
  // Absent: begin = end = 0.
  double noiseBeginSeconds = 0.0, noiseEndSeconds = 0.0;
  bool hasNoiseWindow() const { return noiseEndSeconds > noiseBeginSeconds; }
};

struct ImpactTestSpec {
  std::string record;  // relative path
  std::vector<std::string> channels;
};

struct DynamicTestSpec {
  std::string excitation;  // relative path of the drive WAV
  std::string record;      // relative path of the scope CSV
  std::string label;
};

struct StaticTestsSpec {
  std::optional<std::string> springsFile;
  double halfPlateLength = 0.065;
  std::optional<std::string> legsFile;
  double gravity = 9.81;
};

struct Session {
  std::filesystem::path folder;  // where session.json lives (empty for a built-in rig)
  std::string name;
  RigSpec rig;
  std::vector<ChannelSpec> channels;
  StaticTestsSpec staticTests;
  std::vector<ImpactTestSpec> impactTests;
  std::optional<IdentificationSpec> identification;
  std::vector<DynamicTestSpec> dynamicTests;
  nlohmann::json raw;  // the manifest as read, unknown fields included

  // Absolute path of a file named in the manifest; refuses absolute paths and paths
  // that leave the session folder (InputError naming `field`).
  std::filesystem::path resolve(const std::string& relative, const std::string& field) const;
};

// Reads folder/session.json (or a session.json path). Errors name the file and field.
Session readSession(const std::filesystem::path& folderOrManifest);
// Parses a manifest already in memory; `source` names it in errors.
Session parseSession(const nlohmann::json& manifest, const std::string& source);

// A location: "hull" or {"leg": i, "height": h}.
Location parseLocation(const nlohmann::json& j, const std::string& source, const std::string& path);
nlohmann::json locationToJson(const Location& l);

// Rig block <-> JSON (v1 fields plus v1.x additions).
RigSpec parseRig(const nlohmann::json& rig, const std::string& source);
nlohmann::json rigToJson(const RigSpec& rig);

// A channel-map entry as session.json holds it (sign and delay only when set).
nlohmann::json channelToJson(const ChannelSpec& c);
// The checks a session file's channels get (known quantity, non-zero sensitivity, sign 1 or
// -1, a location on the rig, unique names): InputError naming "channels[i].field".
void validateChannelMap(const std::vector<ChannelSpec>& channels, const RigSpec& rig);

// The identification block as session.json holds it, and the reader's checks of one
// (the substructure on the rig, min < max, the band, samples, skip): InputError naming
// "identification.field".
nlohmann::json identificationToJson(const IdentificationSpec& id);
void validateIdentification(const IdentificationSpec& id, const RigSpec& rig);

// The shaker records' checks for an edited list: unique non-empty labels, record and
// drive files inside the session folder and present (InputError "dynamic_tests[i].field").
void validateDynamicTests(const Session& s);

// The hammer records of impact_tests: each a file inside the session folder and present,
// its response channels named and none twice (InputError "impact_tests[i].field"). Whether
// the record holds those channels is the importer's to say (it reads the file).
void validateImpactTests(const Session& s);

// The session's manifest as writeSession writes it (unknown fields of `raw` kept).
nlohmann::json sessionToJson(const Session& s);
// Writes the session's manifest atomically (keeps unknown fields of `raw`).
void writeSession(const Session& s, const std::filesystem::path& folder);

}  // namespace spud
