#include "acquisition/scope/scope_record.h"

#include <array>
#include <utility>

#include "core/util/error.h"

namespace spud::acq {
namespace {
constexpr std::array<std::pair<ScopeFormat, const char*>, 11> kNames{{
    {ScopeFormat::Auto, "auto"},
    {ScopeFormat::Tektronix, "tektronix"},
    {ScopeFormat::Rigol, "rigol"},
    {ScopeFormat::Keysight, "keysight"},
    {ScopeFormat::Siglent, "siglent"},
    {ScopeFormat::PicoScope, "picoscope"},
    {ScopeFormat::LeCroy, "lecroy"},
    {ScopeFormat::Owon, "owon"},
    {ScopeFormat::GwInstek, "gwinstek"},
    {ScopeFormat::RohdeSchwarz, "rohdeschwarz"},
    {ScopeFormat::Plain, "plain"},
}};
}  // namespace

std::string formatName(ScopeFormat f) {
  for (const auto& [k, n] : kNames)
    if (k == f) return n;
  return "unknown";
}

ScopeFormat parseFormatName(const std::string& name, const std::string& field) {
  std::string list;
  for (const auto& [k, n] : kNames) {
    if (name == n) return k;
    list += std::string(list.empty() ? "" : "|") + n;
  }
  throw InputError(field, "unknown oscilloscope format '" + name + "' (expected " + list + ")");
}

std::optional<std::size_t> ScopeRecord::findChannel(const std::string& name) const {
  for (std::size_t i = 0; i < channels.size(); ++i)
    if (channels[i].name == name) return i;
  for (std::size_t i = 0; i < channels.size(); ++i)
    if (channels[i].label == name) return i;
  return std::nullopt;
}

}  // namespace spud::acq
