#pragma once
// An oscilloscope CSV export (any layout acquisition/scope imports, plain `time,CH1,...`
// included) as the impact analysis takes it. `spudlab-cli impact` and the desktop
// application's calibration page both read their records through this, so that they
// analyse the same samples and show the same numbers.
#include <filesystem>
#include <string>
#include <vector>

#include "calibration/impact/impact_record.h"

namespace spud::cal {

// The record's `channels` (every channel but `force` when empty) as responses and `force`
// (when not empty) as the hammer. The importer's warnings (with their line numbers) and a
// non-uniform time column are appended to `warnings`. Throws spud::InputError naming the
// file for a record without a time base, a missing channel or a non-finite sample.
ImpactRecord importImpactRecord(const std::filesystem::path& file, const std::vector<std::string>& channels,
                                const std::string& force, std::vector<std::string>& warnings);

}  // namespace spud::cal
