#pragma once
// Test writer: renders a record in one of the vendor layouts the importer reads, with
// the quirks of the real exports (trailing commas, units rows, Start/Increment cells,
// ';' + decimal comma, mV columns, CRLF). Used for round-trip tests and for making
// sample files; it is not an exporter the lab should use for archiving.
#include <string>

#include "acquisition/scope/scope_record.h"

namespace spud::acq {

struct WriterOptions {
  int precision = 17;          // significant digits (17 = exact double round trip)
  bool crlf = false;           // CRLF line ends (most Rigol/LeCroy exports)
  bool decimalComma = false;   // PicoScope/plain: ';' delimiter and ',' decimal separator
  bool millivolts = false;     // PicoScope/plain: channel values in mV, time in ms
  char delimiter = ',';        // plain only (',' ';' or '\t'); decimalComma forces ';'
};

// Returns the file text. Requirements: a uniform record (or explicit `time`), channels
// in V, one channel for Tektronix TDS-style and OWON layouts (Tektronix writes the MSO
// layout when there are several). Throws spud::Error when the layout cannot hold it.
std::string writeScopeCsv(const ScopeRecord& rec, ScopeFormat layout, const WriterOptions& options = {});

}  // namespace spud::acq
