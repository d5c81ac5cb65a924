// The streaming data reader shared by all layouts: the header parser (one per vendor)
// says which columns hold what; this file turns every data row into one sample.
#include "acquisition/scope/scope_import.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "acquisition/scope/csv_fields.h"
#include "acquisition/scope/layout.h"
#include "acquisition/scope/line_reader.h"
#include "acquisition/scope/time_axis.h"
#include "core/util/error.h"

namespace spud::acq {
namespace {
using namespace detail;

constexpr std::size_t kPrefixLines = 64;
constexpr std::size_t kDetailedWarnings = 5;  // per kind, then a count
constexpr double kOverflowMarker = 9.9e37;    // Keysight/Tek write 9.9E37 for off-screen samples

Layout parseHeader(ScopeFormat f, const Prefix& p) {
  switch (f) {
    case ScopeFormat::Tektronix: return parseTektronixHeader(p);
    case ScopeFormat::Rigol: return parseRigolHeader(p);
    case ScopeFormat::Keysight: return parseKeysightHeader(p);
    case ScopeFormat::Siglent: return parseSiglentHeader(p);
    case ScopeFormat::PicoScope: return parsePicoScopeHeader(p);
    case ScopeFormat::LeCroy: return parseLeCroyHeader(p);
    case ScopeFormat::Owon: return parseOwonHeader(p);
    case ScopeFormat::GwInstek: return parseGwInstekHeader(p);
    case ScopeFormat::RohdeSchwarz:
    case ScopeFormat::Plain: return parseHeaderlessOrPlain(p, f);
    case ScopeFormat::Auto: break;
  }
  throw InputError(p.source, "unrecognised oscilloscope layout (first line '" + p.lines.front().substr(0, 60) +
                                 "'); name it with --format tektronix|rigol|keysight|siglent|picoscope|lecroy|owon|"
                                 "gwinstek|rohdeschwarz|plain");
}

bool blank(std::string_view line, char delim) {
  for (char c : line)
    if (c != ' ' && c != '\t' && c != delim) return false;
  return true;
}

// What every layout must satisfy before a row is read.
void checkLayout(const Layout& L, const Prefix& p) {
  if ((L.timeMode == TimeMode::RowIndex || L.timeMode == TimeMode::IndexColumn) &&
      !(std::isfinite(L.increment) && L.increment > 0.0)) {
    std::ostringstream v;
    v << L.increment;
    throw InputError(p.source, "the header's sample interval is " + v.str() + " s; it must be a positive number");
  }
  if (!std::isfinite(L.start)) throw InputError(p.source, "the header's start time is not a finite number");
  for (std::size_t i = 0; i < L.channels.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (L.channels[i].name == L.channels[k].name)
        throw InputError(p.source, "columns " + std::to_string(L.channels[k].column + 1) + " and " +
                                       std::to_string(L.channels[i].column + 1) + " are both named '" +
                                       L.channels[i].name + "'; channel names must be unique");
}

class DataReader {
 public:
  DataReader(const Layout& L, ScopeRecord& rec, const ImportOptions& o) : L_(L), rec_(rec), o_(o) {
    needFields_ = 1;
    for (const auto& c : L.channels) needFields_ = std::max(needFields_, c.column + 1);
    if (L.timeMode == TimeMode::Column || L.timeMode == TimeMode::IndexColumn)
      needFields_ = std::max(needFields_, L.timeColumn + 1);
    if (L.secondTimeColumn) needFields_ = std::max(needFields_, *L.secondTimeColumn + 1);
    explicitTime_ = L.timeMode == TimeMode::Column || L.timeMode == TimeMode::IndexColumn;
  }

  std::size_t columns() const { return rec_.channels.size() + (explicitTime_ ? 1 : 0); }

  void reserve(std::size_t rows) {
    rows = std::min(rows, o_.maxSamples / columns() + 1);
    for (auto& c : rec_.channels) c.values.reserve(rows);
    if (explicitTime_) rec_.time.reserve(rows);
  }

  void row(std::string_view line, std::size_t lineNo) {
    if (blank(line, L_.delim)) {
      if (!rec_.channels.front().values.empty()) pendingBlank_ = lineNo;
      return;
    }
    if (pendingBlank_) {
      warn(blankWarnings_, pendingBlank_, "blank line inside the data skipped");
      pendingBlank_ = 0;
    }
    splitFields(line, L_.delim, f_);
    if (f_.size() < needFields_)
      throw InputError(rec_.source + " line " + std::to_string(lineNo),
                       "row has " + std::to_string(f_.size()) + " fields but the header describes " +
                           std::to_string(needFields_) + " columns (ragged row)");
    // Blank fields past the described columns are the vendors' trailing delimiters; a
    // value there would be dropped silently (a decimal comma in a ',' file splits every
    // number in two), so it is refused.
    for (std::size_t i = needFields_; i < f_.size(); ++i)
      if (!trim(f_[i]).empty())
        throw InputError(rec_.source + " line " + std::to_string(lineNo) + " column " + std::to_string(i + 1),
                         "row has a value beyond the " + std::to_string(needFields_) + " columns the header describes" +
                             (L_.delim == ',' && !L_.decimalComma ? " (a decimal comma in a comma-separated file?)" : ""));
    if ((count_ + 1) * columns() > o_.maxSamples)
      throw InputError(rec_.source + " line " + std::to_string(lineNo),
                       "the record is larger than the " + std::to_string(o_.maxSamples) + " values SpudLab imports at once (" +
                           std::to_string(count_) + " rows of " + std::to_string(columns()) +
                           " columns read so far); export a shorter record or fewer channels");
    if (lineMap_.empty() || lineMap_.back().second + (count_ - lineMap_.back().first) != lineNo)
      lineMap_.emplace_back(count_, lineNo);
    if (explicitTime_) {
      double t = number(L_.timeColumn, lineNo, true);
      t = L_.timeMode == TimeMode::Column ? t * L_.timeScale : L_.start + t * L_.increment;
      rec_.time.push_back(t);
      if (L_.secondTimeColumn) {
        const double t2 = number(*L_.secondTimeColumn, lineNo, true) * L_.timeScale;
        if (std::abs(t2 - t) > 1e-12 + 1e-9 * std::abs(t))
          warn(timeMismatch_, lineNo, "the second block's TIME differs from the first block's");
      }
    }
    for (std::size_t k = 0; k < L_.channels.size(); ++k) {
      const ColumnSpec& c = L_.channels[k];
      ScopeChannel& ch = rec_.channels[k];
      double v = number(c.column, lineNo, false);
      if (std::isnan(v)) {
        if (ch.invalidSamples++ == 0) ch.firstInvalidSample = count_;
      } else {
        if (std::abs(v) >= kOverflowMarker) v = v > 0 ? HUGE_VAL : -HUGE_VAL;
        v *= c.scale;
        if (std::isinf(v) || (o_.railLow && v <= *o_.railLow) || (o_.railHigh && v >= *o_.railHigh)) {
          if (ch.clippedSamples++ == 0) ch.firstClippedSample = count_;
        }
      }
      ch.values.push_back(v);
    }
    ++count_;
  }

  std::size_t lineOf(std::size_t sample) const {
    auto it = std::upper_bound(lineMap_.begin(), lineMap_.end(), std::make_pair(sample, SIZE_MAX));
    if (it == lineMap_.begin()) return 0;
    --it;
    return it->second + (sample - it->first);
  }

  std::size_t count() const { return count_; }

  void finish() {
    summarise(emptyWarnings_, "empty value(s) stored as NaN");
    summarise(blankWarnings_, "blank line(s) inside the data skipped");
    summarise(timeMismatch_, "row(s) where the second TIME column differs");
  }

 private:
  double number(std::size_t col, std::size_t lineNo, bool isTime) {
    double v = 0;
    switch (parseNumber(f_[col], L_.decimalComma, v)) {
      case NumberStatus::Ok:
        if (isTime && !std::isfinite(v))
          throw InputError(rec_.source + " line " + std::to_string(lineNo) + " column " + std::to_string(col + 1),
                           "the time value '" + std::string(trim(f_[col]).substr(0, 40)) + "' is not a finite number");
        return v;
      case NumberStatus::Empty:
        if (isTime)
          throw InputError(rec_.source + " line " + std::to_string(lineNo) + " column " + std::to_string(col + 1),
                           "the time value is empty");
        warn(emptyWarnings_, lineNo, "column " + std::to_string(col + 1) + " is empty; stored as NaN");
        return std::numeric_limits<double>::quiet_NaN();
      case NumberStatus::NotANumber: break;
    }
    throw InputError(rec_.source + " line " + std::to_string(lineNo) + " column " + std::to_string(col + 1),
                     "'" + std::string(trim(f_[col]).substr(0, 40)) + "' is not a number");
  }

  void warn(std::size_t& counter, std::size_t line, const std::string& msg) {
    if (counter++ < kDetailedWarnings) rec_.warnings.push_back({line, msg});
  }
  void summarise(std::size_t counter, const std::string& what) {
    if (counter > kDetailedWarnings)
      rec_.warnings.push_back({0, std::to_string(counter) + " " + what + " in all (first " +
                                      std::to_string(kDetailedWarnings) + " listed)"});
  }

  const Layout& L_;
  ScopeRecord& rec_;
  const ImportOptions& o_;
  std::vector<std::string_view> f_;
  std::size_t needFields_ = 1, count_ = 0, pendingBlank_ = 0;
  std::size_t emptyWarnings_ = 0, blankWarnings_ = 0, timeMismatch_ = 0;
  bool explicitTime_ = false;
  std::vector<std::pair<std::size_t, std::size_t>> lineMap_;  // (sample, line) at each jump
};

void setUpRecord(const Layout& L, ScopeRecord& rec) {
  rec.format = L.format;
  rec.model = L.model;
  rec.metadata = L.metadata;
  rec.warnings = L.warnings;
  for (const ColumnSpec& c : L.channels) {
    ScopeChannel ch;
    ch.name = c.name;
    ch.label = c.label;
    ch.unit = c.unit;
    ch.fileUnit = c.fileUnit;
    ch.probeAttenuation = c.probe;
    rec.channels.push_back(std::move(ch));
  }
}

void finishTimeAxis(const Layout& L, const ImportOptions& o, const DataReader& r, ScopeRecord& rec) {
  const auto lineOf = [&r](std::size_t i) { return r.lineOf(i); };
  switch (L.timeMode) {
    case TimeMode::Column:
    case TimeMode::IndexColumn:
      analyseTimeColumn(rec, lineOf, L.increment, o.uniformTolerance, L.format == ScopeFormat::LeCroy);
      break;
    case TimeMode::RowIndex:
      rec.startTime = L.start;
      rec.sampleInterval = L.increment;
      break;
    case TimeMode::None:
      rec.startTime = 0.0;
      if (!o.sampleInterval)
        rec.warnings.push_back({0, "the file carries no time axis; give the sample interval (--sample-interval)"});
      break;
  }
  if (o.sampleInterval) {
    if (std::isfinite(rec.sampleInterval) && std::abs(rec.sampleInterval - *o.sampleInterval) > 1e-6 * *o.sampleInterval)
      rec.warnings.push_back({0, "the given sample interval overrides the file's " + std::to_string(rec.sampleInterval) + " s"});
    rec.sampleInterval = *o.sampleInterval;
    if (!rec.time.empty() && rec.segmentStarts.size() == 1) rec.time.clear();
  }
  if (L.format == ScopeFormat::LeCroy && L.declaredSegments > 1 && rec.segmentStarts.size() != L.declaredSegments)
    rec.warnings.push_back({0, "header declares " + std::to_string(L.declaredSegments) + " segments but the time column restarts " +
                                   std::to_string(rec.segmentStarts.size() - 1) + " times"});
  if (o.resampleNonUniform && !rec.uniformTime) resampleUniform(rec);
}

ScopeRecord importFrom(LineReader& in, const ImportOptions& o) {
  Prefix p;
  p.source = in.name();
  std::string_view line;
  while (p.lines.size() < kPrefixLines && in.next(line)) p.lines.emplace_back(line);
  p.reachedEnd = p.lines.size() < kPrefixLines;
  while (!p.lines.empty() && trim(p.lines.back()).empty() && p.reachedEnd) p.lines.pop_back();
  if (p.lines.empty()) throw InputError(p.source, "the file is empty");
  const ScopeFormat f = o.format == ScopeFormat::Auto ? detectFormat(p) : o.format;
  const Layout L = parseHeader(f, p);
  checkLayout(L, p);
  ScopeRecord rec;
  rec.source = p.source;
  setUpRecord(L, rec);
  DataReader r(L, rec, o);
  // Reserve from the size of the first data lines, so a 10M-row file does not double
  // its vectors' capacity on the last growth step.
  std::size_t bytes = 0, rows = 0;
  for (std::size_t i = L.dataStartLine - 1; i < p.lines.size(); ++i, ++rows) bytes += p.lines[i].size() + 1;
  if (rows > 0 && in.sizeBytes() > 0) r.reserve(in.sizeBytes() / std::max<std::size_t>(1, bytes / rows) + 16);
  for (std::size_t i = L.dataStartLine - 1; i < p.lines.size(); ++i) r.row(p.lines[i], i + 1);
  while (in.next(line)) r.row(line, in.lineNumber());
  if (r.count() == 0)
    throw InputError(p.source + " line " + std::to_string(std::min(L.dataStartLine, p.lines.size())),
                     "header but no data rows");
  r.finish();
  finishTimeAxis(L, o, r, rec);
  if (L.declaredLength && *L.declaredLength != rec.samples())
    rec.warnings.push_back({0, "header states " + std::to_string(*L.declaredLength) + " samples but the file holds " +
                                   std::to_string(rec.samples()) + (rec.samples() < *L.declaredLength ? " (truncated export?)" : "")});
  for (ScopeChannel& c : rec.channels) {
    const auto it = o.actualProbeAttenuation.find(c.name);
    if (it == o.actualProbeAttenuation.end()) continue;
    const double setting = std::isfinite(c.probeAttenuation) ? c.probeAttenuation : 1.0;
    for (double& v : c.values) v *= it->second / setting;
    rec.warnings.push_back({0, c.name + " rescaled for a " + std::to_string(it->second) + "x probe (scope set to " +
                                   std::to_string(setting) + "x)"});
    c.probeAttenuation = it->second;
  }
  for (const ScopeChannel& c : rec.channels)
    if (c.invalidSamples > 0)
      rec.warnings.push_back({r.lineOf(c.firstInvalidSample), c.name + ": " + std::to_string(c.invalidSamples) +
                                                                  " sample(s) empty or NaN, stored as NaN; first at this line"});
  for (const ScopeChannel& c : rec.channels)
    if (c.clippedSamples > 0)
      rec.warnings.push_back({r.lineOf(c.firstClippedSample), c.name + ": " + std::to_string(c.clippedSamples) +
                                                                  " clipped sample(s) (overflow marker, infinity or rail); first at this line"});
  return rec;
}

}  // namespace

ScopeRecord importScopeCsv(const std::filesystem::path& path, const ImportOptions& options) {
  LineReader in(path);
  return importFrom(in, options);
}

ScopeRecord importScopeCsvText(std::string_view text, const std::string& name, const ImportOptions& options) {
  LineReader in(text, name);
  return importFrom(in, options);
}

}  // namespace spud::acq
