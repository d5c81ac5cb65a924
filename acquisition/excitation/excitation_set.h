#pragma once
// A campaign's set of drive files: `count` WAV files with seeds seed..seed+count-1, each
// with its sidecar <name>.json (session-v1 excitation/*.wav), written to one folder.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "acquisition/excitation/excitation_generator.h"
#include "acquisition/excitation/excitation_options.h"

namespace spud::acq {

struct ExcitationFile {
  std::filesystem::path wav;
  std::filesystem::path sidecar;
  Excitation excitation;
};

// File name of set member `index` (0-based): prefix + index+1, zero-padded to at least
// two digits ("force01.wav" ... "force10.wav").
std::string excitationFileName(const std::string& prefix, int index, int count);

// The sidecar document: generator, type, seed, band, rate, samples, tail, ramp, level
// (RMS, peak, crest in FS), format and, when given, the V/FS and N/V scalings with the
// levels they imply in volts and newtons.
nlohmann::json excitationSidecar(const ExcitationOptions& o, const Excitation& ex, const std::string& wavName);

// Generates and writes the whole set into `folder` (created if missing). Before anything
// is written, every target name is checked (an existing .wav or .json refuses the set,
// spud::InputError naming the file, unless `overwrite`) and every member is generated
// (so a refusal leaves the folder untouched). Each file is written atomically (see
// writeWav); the sidecar follows its .wav.
std::vector<ExcitationFile> writeExcitationSet(const ExcitationOptions& o, const std::filesystem::path& folder,
                                               const std::string& prefix = "force", bool overwrite = false);

}  // namespace spud::acq
