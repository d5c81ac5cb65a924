// spudlab-cli vlab: the virtual lab (tools/virtual_lab). Simulates a case on the truth
// model and writes a complete v1 session plus a separate truth.json.
//
//   spudlab-cli vlab CASE.json --out SESSION_DIR --truth TRUTH.json [--force] [--json]
//   spudlab-cli vlab --list-effects [--json]
#include <ostream>

#include <nlohmann/json.hpp>

#include "app/cli/command_registry.h"
#include "core/util/error.h"
#include "tools/virtual_lab/virtual_lab.h"

namespace {

using spud::cli::CliArgs;
using spud::cli::UsageError;
namespace vlab = spud::vlab;

int listEffects(const CliArgs& a, std::ostream& out) {
  if (a.flag("json")) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const vlab::EffectInfo& e : vlab::effectCatalogue())
      list.push_back({{"name", e.name}, {"description", e.description}, {"parameters", e.defaults},
                      {"realistic_range", e.realisticRange}});
    out << nlohmann::ordered_json{{"effects", list}}.dump(2) << "\n";
    return 0;
  }
  for (const vlab::EffectInfo& e : vlab::effectCatalogue())
    out << e.name << ": " << e.description << "\n    defaults " << e.defaults.dump() << "\n    realistic: "
        << e.realisticRange << "\n";
  return 0;
}

int runVlab(const CliArgs& a, std::ostream& out, std::ostream&) {
  if (a.flag("list-effects")) {
    if (!a.positionals().empty()) throw UsageError{"--list-effects takes no case file"};
    return listEffects(a, out);
  }
  if (a.positionals().size() != 1) throw UsageError{"expected one case file (CASE.json)"};
  const auto dir = a.option("out");
  if (!dir) throw UsageError{"--out SESSION_DIR is required"};
  const auto truthPath = a.option("truth");
  if (!truthPath) throw UsageError{"--truth TRUTH.json is required (it must lie outside the session folder)"};
  const vlab::VlabCase c = vlab::readCase(a.positionals().front());
  const vlab::VirtualLab lab(c);
  const nlohmann::json truth = lab.writeSession(*dir, *truthPath, a.flag("force"));
  if (a.flag("json")) {
    out << nlohmann::json{{"session", *dir},
                          {"truth", *truthPath},
                          {"case", c.name},
                          {"effects", truth["effects"]},
                          {"modes", truth["modes"]},
                          {"records", truth["records"].size()}}
                   .dump(2)
        << "\n";
    return 0;
  }
  out << "wrote session " << *dir << " (" << truth["records"].size() << " scope records";
  if (c.statics.springs || c.statics.legs) out << ", static tables";
  out << ") and truth " << *truthPath << "\n";
  out << "  truth first sway mode " << truth["modes"]["complete_hz"][0].get<double>() << " Hz (manifest model "
      << truth["modes"]["nominal_complete_hz"][0].get<double>() << " Hz)\n";
  return 0;
}

const bool registered = spud::cli::registerCommand(
    {"vlab", "virtual lab: simulate a case and write a session plus its truth",
     "vlab CASE.json --out SESSION_DIR --truth TRUTH.json [--force] [--json]\n"
     "       vlab --list-effects [--json]\n"
     "  Writes SESSION_DIR atomically (refuses a non-empty folder unless --force) and the\n"
     "  unmodelled effects and measurement settings into TRUTH.json only.",
     {"json", "force", "list-effects"},
     {"out", "truth"},
     &runVlab});

}  // namespace
