// Every real export in ../shared/realdata/scope-csv/ imports with the channel count,
// sample interval and sample count that PROVENANCE.md states (the interval, where the
// provenance only shows the time column, is the step of that column), and a few values
// agree with an independent reading of the raw text.
#include <gtest/gtest.h>

#include <cmath>

#include "acquisition/scope/scope_import.h"
#include "raw_text.h"
#include "support/expect_close.h"

using namespace spud;
using acq::ScopeFormat;

namespace {

std::string real(const std::string& f) { return test::sharedPath("realdata/scope-csv/" + f); }

struct Expect {
  const char* file;
  ScopeFormat format;
  std::size_t channels;
  std::size_t samples;
  double interval;  // s
};

// Provenance table rows #1-#29 (#21 needs the interval from its external XML header).
const Expect kFiles[] = {
    {"tektronix-TDS2014C-1.csv", ScopeFormat::Tektronix, 1, 2500, 4e-5},
    {"tektronix-TDS2002B-ch1-2.csv", ScopeFormat::Tektronix, 1, 2500, 2e-6},
    {"tektronix-TDS2002B-ch2-2.csv", ScopeFormat::Tektronix, 1, 2500, 2e-6},
    {"tektronix-TBS1022-3.csv", ScopeFormat::Tektronix, 1, 2500, 2e-6},
    {"tektronix-MSO3012-4.csv", ScopeFormat::Tektronix, 2, 2979, 4e-8},
    {"tektronix-MDO3012-2ch+math-5.csv", ScopeFormat::Tektronix, 3, 2979, 4e-10},
    {"siglent-SDS1202X-E-1.csv", ScopeFormat::Siglent, 1, 2988, 2e-6},
    {"siglent-SDS-sourceCH-2ch-2.csv", ScopeFormat::Siglent, 2, 2998, 4e-6},
    {"keysight-infiniivision-1.csv", ScopeFormat::Keysight, 2, 2000, 1e-9},
    {"keysight-infiniivision-3ch-1-2-4-2.csv", ScopeFormat::Keysight, 3, 2000, 2.5e-4},
    {"agilent-MSO7034A-csv-2ch-1.csv", ScopeFormat::Keysight, 2, 1000, 2e-6},
    {"agilent-MSO7034A-asciixy-ch1-2.csv", ScopeFormat::Keysight, 1, 100, 2e-5},
    {"rigol-DS1074Z-1.csv", ScopeFormat::Rigol, 2, 1200, 1e-4},
    {"rigol-DS1000Z-3ch-2.csv", ScopeFormat::Rigol, 3, 3000, 4e-9},
    {"rigol-DS1054Z-4ch-3.csv", ScopeFormat::Rigol, 4, 1200, 5e-10},
    {"rigol-DS1102E-2ch-4.csv", ScopeFormat::Rigol, 2, 600, 2e-6},
    {"rigol-DS1204B-4ch-5.csv", ScopeFormat::Rigol, 4, 2998, 8e-6},
    {"rigol-DS2072A-2ch-6.csv", ScopeFormat::Rigol, 2, 1400, 5e-6},
    {"rigol-DS4024-2ch-7.csv", ScopeFormat::Rigol, 2, 1356, 2e-6},
    {"rohdeschwarz-RTP-time2ch-1.Wfm.csv", ScopeFormat::RohdeSchwarz, 2, 4000, 2.5e-11},
    {"picoscope-2ch-mixedunits-1.csv", ScopeFormat::PicoScope, 2, 1603, 3.334e-3},
    {"picoscope-2ch-semicolon-decimalcomma-2.csv", ScopeFormat::PicoScope, 2, 2445, 4.096e-5},
    {"picoscope-1ch-semicolon-decimalcomma-3.csv", ScopeFormat::PicoScope, 1, 7817, 1.28e-6},
    {"lecroy-WS4054HD-2seg-1.csv", ScopeFormat::LeCroy, 1, 2504, 8e-9},
    {"owon-HDS242-ch1-1.csv", ScopeFormat::Owon, 1, 8000, 1e-4},
    {"owon-HDS242-ch2-unknownfreq-2.csv", ScopeFormat::Owon, 1, 4000, 8e-8},
    {"gwinstek-GDS-rawadc-1.csv", ScopeFormat::GwInstek, 1, 4000, 4e-6},
    {"gwinstek-GDS-format2.0E-2.csv", ScopeFormat::GwInstek, 1, 2974, 2e-5},
};

}  // namespace

TEST(RealScopeExports, EveryFileHasTheProvenanceCounts) {
  for (const Expect& e : kFiles) {
    SCOPED_TRACE(e.file);
    const acq::ScopeRecord r = acq::importScopeCsv(real(e.file));
    EXPECT_EQ(r.format, e.format);
    EXPECT_EQ(r.channels.size(), e.channels);
    EXPECT_EQ(r.samples(), e.samples);
    for (const auto& c : r.channels) EXPECT_EQ(c.values.size(), e.samples) << c.name;
    // The column estimate of jittery time columns (float32 Rigol, Siglent) is within 1e-6.
    EXPECT_TRUE(test::relClose(r.sampleInterval, e.interval, 1e-6));
  }
}

TEST(RealScopeExports, AutoDetectionAndForcedFormatAgree) {
  for (const Expect& e : kFiles) {
    SCOPED_TRACE(e.file);
    acq::ImportOptions o;
    o.format = e.format;
    EXPECT_EQ(acq::importScopeCsv(real(e.file), o).samples(), e.samples);
  }
}

TEST(RealScopeExports, HeaderlessRohdeSchwarzNeedsTheIntervalFromItsXmlHeader) {
  const std::string f = real("rohdeschwarz-RTP-2ch-notime-2.Wfm.csv");
  const acq::ScopeRecord bare = acq::importScopeCsv(f);
  EXPECT_EQ(bare.channels.size(), 2u);
  EXPECT_EQ(bare.samples(), 4000u);
  EXPECT_TRUE(std::isnan(bare.sampleInterval));
  acq::ImportOptions o;
  o.sampleInterval = 1.25e-6;  // XStart=-0.0025, XStop=0.0025, 4000 points (rs_rtp_02.bin)
  const acq::ScopeRecord r = acq::importScopeCsv(f, o);
  EXPECT_DOUBLE_EQ(r.sampleInterval, 1.25e-6);
  EXPECT_DOUBLE_EQ(r.channels[1].values[3999], test::rawCell(f, 4000, 1));
}

TEST(RealScopeExports, SpotValuesMatchTheRawText) {
  {  // TDS: data in columns 3-4 of every row, including the metadata rows.
    const std::string f = real("tektronix-TDS2014C-1.csv");
    const auto r = acq::importScopeCsv(f);
    EXPECT_EQ(r.channels[0].name, "CH1");
    EXPECT_EQ(r.model, "TDS2014C");
    EXPECT_DOUBLE_EQ(r.channels[0].values[1], test::rawCell(f, 2, 4));
    EXPECT_DOUBLE_EQ(r.channels[0].values[2499], test::rawCell(f, 2500, 4));
    EXPECT_NEAR(r.timeAt(2499), test::rawCell(f, 2500, 3), 1e-12);
  }
  {  // TBS: CH2 source, 10x probe noted.
    const auto r = acq::importScopeCsv(real("tektronix-TBS1022-3.csv"));
    EXPECT_EQ(r.channels[0].name, "CH2");
    EXPECT_DOUBLE_EQ(r.channels[0].probeAttenuation, 10.0);
  }
  {  // MDO: math column of block 2, quoted name.
    const std::string f = real("tektronix-MDO3012-2ch+math-5.csv");
    const auto r = acq::importScopeCsv(f);
    EXPECT_EQ(r.channels[2].name, "MATH<CH1*CH2>");
    EXPECT_EQ(r.channels[2].unit, "VV");
    EXPECT_DOUBLE_EQ(r.channels[2].values[0], test::rawCell(f, 22, 5));
    EXPECT_DOUBLE_EQ(r.channels[0].probeAttenuation, 10.0);
    EXPECT_DOUBLE_EQ(r.channels[1].probeAttenuation, 1.0);
  }
  {  // Keysight: bare channel numbers, not contiguous.
    const std::string f = real("keysight-infiniivision-3ch-1-2-4-2.csv");
    const auto r = acq::importScopeCsv(f);
    EXPECT_EQ(r.channels[2].name, "CH4");
    EXPECT_DOUBLE_EQ(r.channels[2].values[1999], test::rawCell(f, 2002, 3));
  }
  {  // Agilent: the last row's empty values are NaN, counted and warned, not dropped.
    const auto r = acq::importScopeCsv(real("agilent-MSO7034A-csv-2ch-1.csv"));
    EXPECT_TRUE(std::isnan(r.channels[0].values[999]));
    EXPECT_EQ(r.channels[1].invalidSamples, 1u);
    bool warned = false;
    for (const auto& w : r.warnings) warned |= w.line == 1002;
    EXPECT_TRUE(warned);
  }
  {  // Rigol DS4024: index starts at 22, t = Start + X * Increment.
    const auto r = acq::importScopeCsv(real("rigol-DS4024-2ch-7.csv"));
    EXPECT_NEAR(r.startTime, -1.4e-3 + 22 * 2e-6, 1e-15);
  }
  {  // Rigol DS1074Z: no X column, t0 from the units row.
    const std::string f = real("rigol-DS1074Z-1.csv");
    const auto r = acq::importScopeCsv(f);
    EXPECT_DOUBLE_EQ(r.startTime, -6e-2);
    EXPECT_DOUBLE_EQ(r.channels[1].values[0], test::rawCell(f, 3, 1));
  }
  {  // PicoScope: mixed units (mV, V) and ; with decimal comma in ms.
    const std::string f = real("picoscope-2ch-mixedunits-1.csv");
    const auto r = acq::importScopeCsv(f);
    EXPECT_DOUBLE_EQ(r.channels[0].values[0], test::rawCell(f, 4, 1) * 1e-3);
    EXPECT_DOUBLE_EQ(r.channels[1].values[0], test::rawCell(f, 4, 2));
    EXPECT_EQ(r.channels[0].name, "CH1");
    EXPECT_EQ(r.channels[1].name, "CH2");
    const std::string g = real("picoscope-2ch-semicolon-decimalcomma-2.csv");
    const auto s = acq::importScopeCsv(g);
    EXPECT_DOUBLE_EQ(s.channels[1].values[0], test::rawCell(g, 4, 2, ';', true) * 1e-3);
    EXPECT_NEAR(s.startTime, test::rawCell(g, 4, 0, ';', true) * 1e-3, 1e-15);
  }
  {  // LeCroy: two segments of 1252, time restarts, 3-digit exponents, no final newline.
    const std::string f = real("lecroy-WS4054HD-2seg-1.csv");
    const auto r = acq::importScopeCsv(f);
    ASSERT_EQ(r.segmentStarts.size(), 2u);
    EXPECT_EQ(r.segmentStarts[1], 1252u);
    EXPECT_EQ(r.model, "WS4054HD");
    EXPECT_DOUBLE_EQ(r.channels[0].values[2503], test::rawCell(f, 2510, 1));
    EXPECT_DOUBLE_EQ(r.time[1252], test::rawCell(f, 1259, 0));
  }
  {  // OWON: values in mV from the title, dt from "100.00uS".
    const std::string f = real("owon-HDS242-ch1-1.csv");
    const auto r = acq::importScopeCsv(f);
    EXPECT_DOUBLE_EQ(r.channels[0].values[0], test::rawCell(f, 12, 1) * 1e-3);
    EXPECT_EQ(r.channels[0].name, "CH1");
  }
  {  // GW Instek raw ADC codes stay codes, with a warning.
    const auto r = acq::importScopeCsv(real("gwinstek-GDS-rawadc-1.csv"));
    EXPECT_EQ(r.channels[0].unit, "ADC code");
    EXPECT_DOUBLE_EQ(r.channels[0].values[0], -1.0);
  }
}

TEST(RealScopeExports, TruncatedExportsAreReportedNotHidden) {
  const auto r = acq::importScopeCsv(real("tektronix-MSO3012-4.csv"));
  bool found = false;
  for (const auto& w : r.warnings) found |= w.message.find("10000") != std::string::npos;
  EXPECT_TRUE(found);
}

TEST(RealScopeExports, JitteryTimeColumnIsMeasuredButUniformEnough) {
  const auto r = acq::importScopeCsv(real("siglent-SDS-sourceCH-2ch-2.csv"));
  EXPECT_TRUE(r.uniformTime);
  EXPECT_GT(r.maxTimeDeviation, 0.0);
  EXPECT_LT(r.maxTimeDeviation, 0.01 * r.sampleInterval);
  std::cout << "[siglent 2ch] max time deviation " << r.maxTimeDeviation << " s of dt " << r.sampleInterval << "\n";
}
