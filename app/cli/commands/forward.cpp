// spudlab-cli forward: the forward analysis of a rig, the main job until the campaign
// runner exists: natural frequencies, and the response of every sensor channel to a
// band-limited random force on the hull, simulated in the time domain (Newmark at a fine
// internal step) and predicted in the frequency domain (G S_p G^H) as a cross-check.
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/command_registry.h"
#include "app/cli/commands/session_source.h"
#include "core/analysis/frequency_response.h"
#include "core/analysis/modal.h"
#include "core/analysis/newmark.h"
#include "core/dsp/random_signal.h"
#include "core/model/frame_model.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace spud::cli {
namespace {

using nlohmann::json;

std::string siUnit(const OutputSpec& o) {
  static const char* lin[] = {"m", "m/s", "m/s^2"};
  static const char* ang[] = {"rad", "rad/s", "rad/s^2"};
  return (o.component == Component::Theta ? ang : lin)[static_cast<int>(o.derivative)];
}

int runForward(const CliArgs& args, std::ostream& out, std::ostream& err) {
  const auto t0 = std::chrono::steady_clock::now();
  const Session s = loadSessionOrRig(args);
  const double rate = args.number("rate", 2000.0), duration = args.number("duration", 2.0);
  const double forceRms = args.number("force-rms", 1.0);
  const long oversample = args.integer("oversample", 8), seed = args.integer("seed", 1);
  double fLo = 0.0, fHi = rate / 2.0;
  if (const auto band = args.option("band")) {
    std::istringstream in(*band);
    char comma = 0;
    if (!(in >> fLo >> comma >> fHi) || comma != ',') throw UsageError{"--band expects LOW,HIGH in Hz"};
  }
  if (!(rate > 0) || !(duration > 0) || oversample < 1) throw UsageError{"--rate, --duration and --oversample must be positive"};

  // Sensors of the session (forces and voltages are inputs, not predicted responses).
  std::vector<OutputSpec> outs;
  std::vector<std::string> names;
  std::vector<Location> stations;
  for (size_t i = 0; i < s.channels.size(); ++i) {
    const ChannelSpec& c = s.channels[i];
    stations.push_back(c.at);
    if (c.quantity == "force" || c.quantity == "voltage") continue;
    outs.push_back(outputForQuantity(c.quantity, c.at, "channels[" + std::to_string(i) + "].quantity"));
    names.push_back(c.channel);
  }
  if (outs.empty()) {  // a bare rig: report the hull's horizontal acceleration
    outs.push_back(outputForQuantity("acceleration_x", Location::hull(), "hull"));
    names.push_back("hull");
  }
  const FrameModel model = buildFrameModel(s.rig, stations);
  const StructuralMatrices sm = structuralMatrices(model);
  const ModalResult modes = modalAnalysis(model);

  // Time domain: the force is band-limited, so it is represented exactly at the fine
  // internal rate; Newmark runs there (omega dt small for every mode below fHi) and the
  // outputs are taken at the recording rate.
  const double fineRate = rate * static_cast<double>(oversample);
  const Eigen::Index fineSteps = static_cast<Eigen::Index>(std::llround(duration * fineRate));
  const Eigen::VectorXd force = forceRms * dsp::bandLimitedNoise(fineSteps, fineRate, fLo, fHi, static_cast<std::uint64_t>(seed));
  const Eigen::VectorXd b = forcePattern(model, Location::hull());
  const TimeResponse r = newmark(sm, b * force.transpose(), {1.0 / fineRate});
  const Eigen::MatrixXd yFine = evaluateOutputs(model, outs, r);
  const Eigen::Index steps = fineSteps / oversample;

  // Frequency domain: output variance = integral of |H|^2 S_p over the force band, on
  // the record's own frequency lines.
  const ModalTransfer H(model, sm, outs, b);
  const double df = fineRate / static_cast<double>(fineSteps), Sp = forceRms * forceRms / (fHi - fLo);
  Eigen::VectorXd var = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(outs.size()));
  for (Eigen::Index k = 1; k <= fineSteps / 2; ++k) {
    const double f = static_cast<double>(k) * df;
    if (f < fLo || f > fHi) continue;
    var += H.at(2 * std::numbers::pi * f).col(0).cwiseAbs2() * Sp * df;
  }

  json doc;
  doc["rig"] = s.rig.name.empty() ? s.name : s.rig.name;
  doc["dofs"] = model.dofCount();
  json freqs = json::array();
  for (Eigen::Index k = 0; k < std::min<Eigen::Index>(10, modes.omega.size()); ++k) freqs.push_back(modes.frequencyHz()[k]);
  doc["frequencies_hz"] = freqs;
  doc["force"] = {{"at", "hull"}, {"band_hz", {fLo, fHi}}, {"rms_N", forceRms}, {"seed", seed},
                  {"sample_rate_hz", rate}, {"internal_rate_hz", fineRate}, {"samples", steps}};
  json resp = json::array();
  std::ostringstream csv;
  csv << "time_s";
  for (const std::string& n : names) csv << "," << n;
  csv << "\n";
  for (size_t i = 0; i < outs.size(); ++i) {
    Eigen::VectorXd y(steps);
    for (Eigen::Index k = 0; k < steps; ++k) y[k] = yFine(static_cast<Eigen::Index>(i), k * oversample);
    const double rmsTime = std::sqrt(y.squaredNorm() / static_cast<double>(steps));
    resp.push_back({{"channel", names[i]}, {"quantity", outs[i].label}, {"unit", siUnit(outs[i])},
                    {"rms_time_domain", rmsTime}, {"rms_frequency_domain", std::sqrt(var[static_cast<Eigen::Index>(i)])}});
  }
  doc["responses"] = resp;
  if (const auto dir = args.option("out")) {
    for (Eigen::Index k = 0; k < steps; ++k) {
      csv << static_cast<double>(k) / rate;
      for (size_t i = 0; i < outs.size(); ++i) csv << "," << yFine(static_cast<Eigen::Index>(i), k * oversample);
      csv << "\n";
    }
    std::filesystem::create_directories(*dir);
    writeFileAtomically(std::filesystem::path(*dir) / "forward_responses.csv", csv.str());
    doc["responses_file"] = (std::filesystem::path(*dir) / "forward_responses.csv").string();
  }
  doc["elapsed_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (args.flag("json")) {
    out << doc.dump(2) << "\n";
    return 0;
  }
  out << "Forward analysis of " << doc["rig"].get<std::string>() << " (" << model.dofCount() << " DOFs)\n"
      << "Natural frequencies (Hz):";
  for (const json& f : freqs) out << " " << f.get<double>();
  out << "\nResponse to a " << forceRms << " N RMS random force on the hull, " << fLo << "-" << fHi << " Hz, "
      << duration << " s at " << rate << " S/s:\n";
  for (const json& j : resp)
    out << "  " << j["channel"].get<std::string>() << " " << j["quantity"].get<std::string>() << ": RMS "
        << j["rms_time_domain"].get<double>() << " " << j["unit"].get<std::string>() << " (time domain), "
        << j["rms_frequency_domain"].get<double>() << " (frequency domain)\n";
  (void)err;
  return 0;
}

const bool registered = registerCommand(
    {"forward", "forward analysis: frequencies and the response to a random hull force",
     "forward SESSION_OR_RIG [--rig NAME] [--band LOW,HIGH] [--rate HZ] [--duration S] [--force-rms N] [--seed S] "
     "[--oversample K] [--out DIR] [--json]",
     {"json"}, {"rig", "band", "rate", "duration", "force-rms", "seed", "oversample", "out"}, &runForward});

}  // namespace
}  // namespace spud::cli
