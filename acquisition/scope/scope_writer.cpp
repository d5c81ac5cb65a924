#include "acquisition/scope/scope_writer.h"

#include <charconv>
#include <cmath>

#include "core/util/error.h"

namespace spud::acq {
namespace {

class Out {
 public:
  Out(const WriterOptions& o, char delim) : o_(o), d_(delim) {}
  Out& num(double v, double scale = 1.0) {
    char buf[64];
    const double x = v * scale;
    int n = 0;
    if (std::isnan(x)) n = std::snprintf(buf, sizeof buf, "nan");
    else n = std::snprintf(buf, sizeof buf, "%.*g", o_.precision, x);
    if (o_.decimalComma)
      for (int i = 0; i < n; ++i)
        if (buf[i] == '.') buf[i] = ',';
    s_.append(buf, static_cast<std::size_t>(n));
    return *this;
  }
  Out& txt(const std::string& t) { s_ += t; return *this; }
  Out& sep() { s_ += d_; return *this; }
  Out& eol() { s_ += o_.crlf ? "\r\n" : "\n"; return *this; }
  std::string take() { return std::move(s_); }

 private:
  const WriterOptions& o_;
  char d_;
  std::string s_;
};

void requireOneChannel(const ScopeRecord& r, const char* layout) {
  if (r.channels.size() != 1) throw Error(std::string(layout) + " layout holds exactly one channel, record has " +
                                          std::to_string(r.channels.size()));
}

// "CH3" -> "3" (Keysight titles), anything else unchanged.
std::string number(const std::string& ch) { return ch.rfind("CH", 0) == 0 ? ch.substr(2) : ch; }

}  // namespace

std::string writeScopeCsv(const ScopeRecord& r, ScopeFormat layout, const WriterOptions& opt) {
  if (r.channels.empty()) throw Error("cannot write a record without channels");
  const std::size_t n = r.samples();
  const std::size_t m = r.channels.size();
  WriterOptions o = opt;
  const char delim = o.decimalComma ? ';' : (layout == ScopeFormat::Plain ? o.delimiter : ',');
  if (layout != ScopeFormat::PicoScope && layout != ScopeFormat::Plain) o.decimalComma = o.millivolts = false;
  Out w(o, delim);
  const double vScale = o.millivolts ? 1e3 : 1.0, tScale = o.millivolts ? 1e3 : 1.0;
  auto values = [&](std::size_t i) {
    for (const auto& c : r.channels) w.sep().num(c.values[i], vScale);
  };
  switch (layout) {
    case ScopeFormat::Tektronix:
      if (m == 1) {  // TDS/TBS side by side; metadata in cols 0-1 of the first rows
        const std::string meta[][2] = {{"Record Length", std::to_string(n)}, {"Sample Interval", ""},
                                       {"Trigger Point", "0"}, {"", ""}, {"", ""}, {"", ""},
                                       {"Source", r.channels[0].name}, {"Vertical Units", "V"},
                                       {"Model Number", r.model.empty() ? "TDS2014C" : r.model}};
        for (std::size_t i = 0; i < n; ++i) {
          if (i < std::size(meta)) {
            w.txt(meta[i][0]).sep();
            if (i == 1) w.num(r.sampleInterval); else w.txt(meta[i][1]);
          } else {
            w.sep();
          }
          w.sep().sep().num(r.timeAt(i)).sep().num(r.channels[0].values[i]).sep().eol();
        }
        return w.take();
      }
      w.txt("Model,").txt(r.model.empty() ? "MSO3012" : r.model).eol().txt("Firmware Version,2.40").eol().eol();
      w.txt("Sample Interval,").num(r.sampleInterval).txt(",").eol().txt("Record Length,").txt(std::to_string(n)).txt(",").eol();
      w.txt("Vertical Units,V,").eol().txt("Label,,").eol().txt("TIME");
      for (const auto& c : r.channels) w.sep().txt(c.name);
      w.eol();
      for (std::size_t i = 0; i < n; ++i) { w.num(r.timeAt(i)); values(i); w.eol(); }
      return w.take();
    case ScopeFormat::Rigol:
      w.txt("X");
      for (const auto& c : r.channels) w.sep().txt(c.name);
      w.txt(",Start,Increment,").eol().txt("Sequence");
      for (std::size_t k = 0; k < m; ++k) w.txt(",Volt");
      w.sep().num(r.startTime).sep().num(r.sampleInterval).eol();
      for (std::size_t i = 0; i < n; ++i) { w.txt(std::to_string(i)); values(i); w.sep().eol(); }
      return w.take();
    case ScopeFormat::Keysight:
    case ScopeFormat::Siglent:
      w.txt(layout == ScopeFormat::Keysight ? "x-axis" : "Source");
      for (const auto& c : r.channels) w.sep().txt(layout == ScopeFormat::Keysight ? number(c.name) : c.name);
      w.eol().txt(layout == ScopeFormat::Keysight ? "second" : "Second");
      for (std::size_t k = 0; k < m; ++k) w.txt(",Volt");
      w.eol();
      for (std::size_t i = 0; i < n; ++i) { w.num(r.timeAt(i)); values(i); w.eol(); }
      return w.take();
    case ScopeFormat::PicoScope:
    case ScopeFormat::Plain: {
      const bool pico = layout == ScopeFormat::PicoScope;
      w.txt(pico ? "Time" : (o.millivolts ? "time (ms)" : "time"));
      for (std::size_t k = 0; k < m; ++k) {
        const std::string nm = pico ? std::string("Channel ") + static_cast<char>('A' + k) : r.channels[k].name;
        w.sep().txt(nm + (!pico && o.millivolts ? " (mV)" : ""));
      }
      w.eol();
      if (pico) {
        w.txt(o.millivolts ? "(ms)" : "(s)");
        for (std::size_t k = 0; k < m; ++k) w.sep().txt(o.millivolts ? "(mV)" : "(V)");
        w.eol().eol();
      }
      for (std::size_t i = 0; i < n; ++i) { w.num(r.timeAt(i), tScale); values(i); w.eol(); }
      return w.take();
    }
    case ScopeFormat::LeCroy: {
      w.txt("LECROY").txt(r.model.empty() ? "WS4054HD" : r.model).txt(",1,Waveform").eol();
      w.txt("Segments,1,SegmentSize,").txt(std::to_string(n)).eol().txt("Segment,TrigTime,TimeSinceSegment1").eol();
      w.txt("#1,01-Jan-2026 00:00:00,0                 ").eol().txt("Time,Ampl").eol();
      requireOneChannel(r, "LeCroy");
      for (std::size_t i = 0; i < n; ++i) { w.num(r.timeAt(i)); values(i); w.eol(); }
      return w.take();
    }
    case ScopeFormat::Owon: {
      requireOneChannel(r, "OWON");
      w.txt("Channel\t\t\t  :,").txt(r.channels[0].name).eol();
      char dt[64];
      std::snprintf(dt, sizeof dt, "%.*guS", o.precision, r.sampleInterval * 1e6);
      w.txt("Time interval\t\t  :,").txt(dt).eol().eol().txt("index,").txt(r.channels[0].name).txt("_Voltage(mV)").eol();
      for (std::size_t i = 0; i < n; ++i) { w.txt(std::to_string(i)).sep().num(r.channels[0].values[i], 1e3).eol(); }
      return w.take();
    }
    case ScopeFormat::GwInstek: {
      requireOneChannel(r, "GW Instek");
      w.txt("Format,2.0E,").eol().txt("Memory Length,").txt(std::to_string(n)).txt(",").eol();
      w.txt("Source,").txt(r.channels[0].name).txt(",").eol().txt("Vertical Units,V,").eol();
      w.txt("Sampling Period,").num(r.sampleInterval).txt(",").eol().txt("Waveform Data,").eol();
      for (std::size_t i = 0; i < n; ++i) { w.num(r.timeAt(i)).sep().num(r.channels[0].values[i]).sep().eol(); }
      return w.take();
    }
    case ScopeFormat::RohdeSchwarz:
      for (std::size_t i = 0; i < n; ++i) { w.num(r.timeAt(i)); values(i); w.eol(); }
      return w.take();
    case ScopeFormat::Auto: break;
  }
  throw Error("writeScopeCsv: choose a concrete layout, not auto");
}

}  // namespace spud::acq
