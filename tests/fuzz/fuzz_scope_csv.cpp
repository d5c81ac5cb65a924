// libFuzzer target: the oscilloscope CSV importer (acquisition/scope), every layout.
// Each input is imported with vendor detection (as a .csv and as an R&S .Wfm.csv name,
// with and without resampling), through the file path once, and then forced into each
// of the ten layouts, so that every header parser and the shared data reader see every
// input.
#include <cmath>
#include <cstdint>

#include "acquisition/scope/scope_import.h"
#include "core/util/error.h"
#include "tests/fuzz/fuzz_support.h"

namespace {
using namespace spud::acq;
using spud::fuzz::check;

void checkRecord(const ScopeRecord& r) {
  const std::size_t n = r.samples();
  check(!r.channels.empty(), "a record has at least one channel");
  check(n > 0, "a record has at least one sample");
  for (const ScopeChannel& c : r.channels) {
    check(c.values.size() == n, "every channel has the same number of samples");
    check(c.invalidSamples <= n && c.clippedSamples <= n, "invalid/clipped counts within the record");
  }
  check(r.time.empty() || r.time.size() == n, "the time column is empty or one entry per sample");
  check(!r.segmentStarts.empty() && r.segmentStarts.front() == 0, "segmentStarts begins at sample 0");
  for (std::size_t i = 1; i < r.segmentStarts.size(); ++i)
    check(r.segmentStarts[i] > r.segmentStarts[i - 1] && r.segmentStarts[i] < n, "segment starts increase inside the record");
  for (const ImportWarning& w : r.warnings) check(!w.message.empty(), "warnings say something");
  (void)r.timeAt(n - 1);
}

void importOne(std::string_view text, const std::string& name, const ImportOptions& o) {
  try {
    checkRecord(importScopeCsvText(text, name, o));
  } catch (const spud::Error&) {
    // documented refusal
  }
}

}  // namespace

int spud::fuzz::runScopeCsv(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = spud::fuzz::asText(data, size);
  ImportOptions o;
  importOne(text, "fuzz.csv", o);
  importOne(text, "fuzz.Wfm.csv", o);
  o.resampleNonUniform = true;
  importOne(text, "fuzz.csv", o);
  try {
    checkRecord(importScopeCsv(spud::fuzz::writeInput("fuzz.csv", data, size)));
  } catch (const spud::Error&) {
  }
  static constexpr ScopeFormat kForced[] = {ScopeFormat::Tektronix, ScopeFormat::Rigol,    ScopeFormat::Keysight,
                                            ScopeFormat::Siglent,   ScopeFormat::PicoScope, ScopeFormat::LeCroy,
                                            ScopeFormat::Owon,      ScopeFormat::GwInstek, ScopeFormat::RohdeSchwarz,
                                            ScopeFormat::Plain};
  for (ScopeFormat f : kForced) {
    ImportOptions forced;
    forced.format = f;
    forced.resampleNonUniform = true;
    if (f == ScopeFormat::RohdeSchwarz) forced.sampleInterval = 1e-6;
    importOne(text, "fuzz.csv", forced);
  }
  return 0;
}

#ifdef SPUDLAB_FUZZ_ENTRY
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return spud::fuzz::runScopeCsv(data, size);
}
#endif
