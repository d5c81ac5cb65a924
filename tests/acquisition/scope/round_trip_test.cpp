// Signals written by the test writer in each layout re-import with the same values
// (17 significant digits: bit for bit; mV/ms scaling: to 1 ulp-level relative error).
#include <gtest/gtest.h>

#include <cmath>

#include "acquisition/scope/scope_import.h"
#include "acquisition/scope/scope_writer.h"

using namespace spud;
using acq::ScopeFormat;

namespace {
acq::ScopeRecord makeRecord(std::size_t channels, std::size_t n = 500) {
  acq::ScopeRecord r;
  r.sampleInterval = 1e-3;
  r.startTime = -0.1;
  for (std::size_t k = 0; k < channels; ++k) {
    acq::ScopeChannel c;
    c.name = "CH" + std::to_string(k + 1);
    c.unit = "V";
    for (std::size_t i = 0; i < n; ++i) c.values.push_back(std::sin(0.0123 * i * (k + 1)) * 3.7 + 0.1 * k - 1e-7 * i);
    r.channels.push_back(c);
  }
  return r;
}

// Whether `b` holds `a`'s channels, interval, start time and values (to `relTol`
// relative; 0: bit for bit), with the first difference as the failure message.
// `timeBase`: the layout stores the start time (OWON stores only the interval).
::testing::AssertionResult sameRecord(const acq::ScopeRecord& a, const acq::ScopeRecord& b, double relTol, bool timeBase = true) {
  if (a.channels.size() != b.channels.size())
    return ::testing::AssertionFailure() << b.channels.size() << " channels, expected " << a.channels.size();
  if (a.samples() != b.samples()) return ::testing::AssertionFailure() << b.samples() << " samples, expected " << a.samples();
  if (!(std::abs(b.sampleInterval - a.sampleInterval) <= 1e-12 * a.sampleInterval))
    return ::testing::AssertionFailure() << "sample interval " << b.sampleInterval << ", expected " << a.sampleInterval;
  if (timeBase && !(std::abs(b.startTime - a.startTime) <= 1e-12))
    return ::testing::AssertionFailure() << "start time " << b.startTime << ", expected " << a.startTime;
  for (std::size_t k = 0; k < a.channels.size(); ++k) {
    // LeCroy names its single trace "Ampl" whatever the input channel was.
    if (b.format != ScopeFormat::LeCroy && b.channels[k].name != a.channels[k].name)
      return ::testing::AssertionFailure() << "channel " << k << " named " << b.channels[k].name << ", expected " << a.channels[k].name;
    for (std::size_t i = 0; i < a.samples(); ++i) {
      const double x = a.channels[k].values[i], y = b.channels[k].values[i];
      if (relTol == 0 ? x != y : !(std::abs(x - y) <= relTol * std::abs(x)))
        return ::testing::AssertionFailure() << "channel " << k << " sample " << i << ": " << y << ", expected " << x;
    }
  }
  return ::testing::AssertionSuccess();
}
}  // namespace

TEST(ScopeRoundTrip, EveryLayoutReimportsTheWrittenValues) {
  struct Case { ScopeFormat f; std::size_t channels; const char* name; };
  const Case cases[] = {
      {ScopeFormat::Tektronix, 1, "tds.csv"},  {ScopeFormat::Tektronix, 3, "mso.csv"},
      {ScopeFormat::Rigol, 4, "rigol.csv"},     {ScopeFormat::Keysight, 2, "keysight.csv"},
      {ScopeFormat::Siglent, 2, "siglent.csv"}, {ScopeFormat::PicoScope, 2, "pico.csv"},
      {ScopeFormat::LeCroy, 1, "lecroy.csv"},   {ScopeFormat::GwInstek, 1, "gw.csv"},
      {ScopeFormat::Plain, 8, "plain.csv"},     {ScopeFormat::RohdeSchwarz, 2, "rs.Wfm.csv"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const acq::ScopeRecord a = makeRecord(c.channels);
    const std::string text = acq::writeScopeCsv(a, c.f);
    const acq::ScopeRecord b = acq::importScopeCsvText(text, c.name);
    EXPECT_EQ(b.format, c.f);
    EXPECT_TRUE(sameRecord(a, b, 0.0));
  }
}

TEST(ScopeRoundTrip, ScaledUnitsDecimalCommaAndCrlf) {
  const acq::ScopeRecord a = makeRecord(2);
  acq::WriterOptions o;
  o.millivolts = true;
  o.decimalComma = true;
  o.crlf = true;
  EXPECT_TRUE(sameRecord(a, acq::importScopeCsvText(acq::writeScopeCsv(a, ScopeFormat::PicoScope, o), "p.csv"), 1e-15));
  EXPECT_TRUE(sameRecord(a, acq::importScopeCsvText(acq::writeScopeCsv(a, ScopeFormat::Plain, o), "q.csv"), 1e-15));
  o = {};
  o.delimiter = '\t';
  EXPECT_TRUE(sameRecord(a, acq::importScopeCsvText(acq::writeScopeCsv(a, ScopeFormat::Plain, o), "t.csv"), 0.0));
  const acq::ScopeRecord one = makeRecord(1);
  EXPECT_TRUE(sameRecord(one, acq::importScopeCsvText(acq::writeScopeCsv(one, ScopeFormat::Owon), "w.csv"), 1e-15, false));
}

TEST(ScopeRoundTrip, PrintedPrecisionIsWhatComesBack) {
  const acq::ScopeRecord a = makeRecord(2, 50);
  acq::WriterOptions o;
  o.precision = 6;
  const acq::ScopeRecord b = acq::importScopeCsvText(acq::writeScopeCsv(a, ScopeFormat::Keysight, o), "k.csv");
  for (std::size_t i = 0; i < 50; ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", a.channels[1].values[i]);
    EXPECT_EQ(b.channels[1].values[i], std::strtod(buf, nullptr));
  }
}
