#include "acquisition/scope/csv_fields.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace spud::acq {

void splitFields(std::string_view line, char delim, std::vector<std::string_view>& out, bool quotes) {
  out.clear();
  if (!quotes) {
    std::size_t start = 0;
    for (;;) {
      const void* p = std::memchr(line.data() + start, delim, line.size() - start);
      if (!p) {
        out.push_back(line.substr(start));
        return;
      }
      const std::size_t i = static_cast<std::size_t>(static_cast<const char*>(p) - line.data());
      out.push_back(line.substr(start, i - start));
      start = i + 1;
    }
  }
  std::size_t i = 0;
  for (;;) {
    std::size_t start = i;
    bool quoted = false;
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i < line.size() && line[i] == '"') {
      quoted = true;
      const std::size_t close = line.find('"', i + 1);
      if (close != std::string_view::npos) {
        out.push_back(line.substr(i + 1, close - i - 1));
        i = close + 1;
        while (i < line.size() && line[i] != delim) ++i;  // ignore anything after the quote
      } else {
        quoted = false;
      }
    }
    if (!quoted) {
      i = start;
      while (i < line.size() && line[i] != delim) ++i;
      out.push_back(line.substr(start, i - start));
    }
    if (i >= line.size()) return;
    ++i;  // skip the delimiter
  }
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

NumberStatus parseNumber(std::string_view f, bool decimalComma, double& value) {
  f = trim(f);
  if (f.empty()) return NumberStatus::Empty;
  char buf[64];
  if (decimalComma) {
    if (f.size() >= sizeof buf) return NumberStatus::NotANumber;
    for (std::size_t i = 0; i < f.size(); ++i) buf[i] = f[i] == ',' ? '.' : f[i];
    f = std::string_view(buf, f.size());
  }
  if (f.front() == '+') {
    f.remove_prefix(1);
    if (f.empty() || f.front() == '-' || f.front() == '+') return NumberStatus::NotANumber;
  }
  const char* end = f.data() + f.size();
  const auto r = std::from_chars(f.data(), end, value);
  if (r.ec == std::errc::result_out_of_range) {
    // Over/underflow of a syntactically valid number: keep its sign and magnitude class.
    const bool neg = f.front() == '-';
    const bool tiny = f.find_first_of("eE") != std::string_view::npos &&
                      f.find('-', f.find_first_of("eE")) != std::string_view::npos;
    value = tiny ? (neg ? -0.0 : 0.0) : (neg ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity());
    return NumberStatus::Ok;
  }
  if (r.ec != std::errc() || r.ptr != end) return NumberStatus::NotANumber;
  return NumberStatus::Ok;
}

bool tryNumber(std::string_view field, double& value, bool decimalComma) {
  return parseNumber(field, decimalComma, value) == NumberStatus::Ok;
}

std::string lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

namespace {
double prefixScale(char p, bool& ok) {
  ok = true;
  switch (p) {
    case 'p': return 1e-12;
    case 'n': return 1e-9;
    case 'u': return 1e-6;
    case 'm': return 1e-3;
    case 'k': case 'K': return 1e3;
    case 'M': return 1e6;
    default: ok = false; return 1.0;
  }
}
}  // namespace

double unitScale(std::string_view unit, std::string& siUnit) {
  std::string_view u = trim(unit);
  if (u.size() >= 2 && u.front() == '(' && u.back() == ')') u = trim(u.substr(1, u.size() - 2));
  siUnit.clear();
  const std::string l = lower(u);
  if (l == "v" || l == "volt" || l == "volts") return siUnit = "V", 1.0;
  if (l == "s" || l == "sec" || l == "second" || l == "seconds") return siUnit = "s", 1.0;
  if (l == "hz") return siUnit = "Hz", 1.0;
  if (u.size() >= 2) {
    bool ok = false;
    const double k = prefixScale(u[0] == 'U' ? 'u' : u[0], ok);  // "US"-style capitals seen on OWON
    const std::string rest = lower(u.substr(1));
    if (ok && (rest == "v" || rest == "volt")) return siUnit = "V", k;
    if (ok && (rest == "s" || rest == "sec")) return siUnit = "s", u[0] == 'M' ? 1e-3 : k;  // "MS" = ms
    if (ok && rest == "hz") return siUnit = "Hz", k;
  }
  return 1.0;
}

bool parseValueWithUnit(std::string_view text, double& value, std::string& siUnit) {
  std::string_view t = trim(text);
  const auto eq = t.find('=');
  if (eq != std::string_view::npos) t = trim(t.substr(eq + 1));  // "F=1.498kHz"
  std::size_t i = 0;
  while (i < t.size() && (std::isdigit(static_cast<unsigned char>(t[i])) || t[i] == '.' || t[i] == '-' || t[i] == '+' ||
                          ((t[i] == 'e' || t[i] == 'E') && i + 1 < t.size() &&
                           (std::isdigit(static_cast<unsigned char>(t[i + 1])) || t[i + 1] == '-' || t[i + 1] == '+'))))
    ++i;
  if (i == 0 || !tryNumber(t.substr(0, i), value)) return false;
  const std::string_view unit = trim(t.substr(i));
  if (unit == "X" || unit == "x") return siUnit = "", true;  // probe factor "10X"
  value *= unitScale(unit, siUnit);
  return true;
}

std::string canonicalChannelName(std::string_view title) {
  std::string_view t = trim(title);
  auto digits = [](std::string_view s) {
    if (s.empty() || s.size() > 2) return false;
    for (char c : s)
      if (!std::isdigit(static_cast<unsigned char>(c))) return false;
    return true;
  };
  if (digits(t)) return "CH" + std::string(t);
  const std::string l = lower(t);
  if (l.rfind("ch", 0) == 0) {
    std::size_t n = 2;
    while (n < t.size() && std::isdigit(static_cast<unsigned char>(t[n]))) ++n;
    if (n > 2 && (n == t.size() || t[n] == '_' || t[n] == ' ' || t[n] == '(')) return "CH" + std::string(t.substr(2, n - 2));
  }
  if (l.size() == 2 && l[0] == 'c' && std::isdigit(static_cast<unsigned char>(l[1]))) return "CH" + std::string(1, l[1]);
  if (l.rfind("channel ", 0) == 0 && l.size() == 9 && l[8] >= 'a' && l[8] <= 'h')
    return "CH" + std::to_string(l[8] - 'a' + 1);
  return std::string(t);
}

}  // namespace spud::acq
