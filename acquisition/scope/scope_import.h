#pragma once
// Oscilloscope CSV import: detects the vendor layout from the header (or takes
// ImportOptions::format), streams the data rows and returns the record in seconds and
// volts with its warnings. Supported: Tektronix TDS/TBS and MSO/DPO/MDO, Rigol
// DS1000Z/E/B/2000/4000, Keysight/Agilent InfiniiVision, Siglent SDS, PicoScope
// (incl. ';' + decimal comma), LeCroy (sequence segments), OWON, GW Instek, header-less
// Rohde & Schwarz, and plain `time,name1,...` CSV.
//
// Contract: every data row becomes one sample or the import fails. Bad input throws
// spud::InputError with where() = "<file> line <n>[ column <c>]" (1-based). Accepted
// oddities (empty cells, truncated exports, non-uniform time, unknown units, ...) are
// reported in ScopeRecord::warnings with their line. Never reads past a syntax error.
#include <filesystem>
#include <string>
#include <string_view>

#include "acquisition/scope/scope_record.h"

namespace spud::acq {

ScopeRecord importScopeCsv(const std::filesystem::path& path, const ImportOptions& options = {});

// Same, from text in memory; `name` stands for the file name in messages (and tells the
// header-less R&S layout apart by its ".Wfm.csv" suffix).
ScopeRecord importScopeCsvText(std::string_view text, const std::string& name, const ImportOptions& options = {});

}  // namespace spud::acq
