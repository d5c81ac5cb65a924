// spudlab-cli waves: the prototype jack-up under JONSWAP waves (thesis ch. 2): the sea
// state, sigma_U and K_d on every wet leg element, the first-mode damping with and
// without hydrodynamic damping, and the response of the deck and of the windward leg's
// substructure nodes in the time domain (Newmark with wave forces and C + C_h) and in
// the frequency domain (eq. 2.27 with the force PSD of eq. 2.29), side by side.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/command_registry.h"
#include "app/cli/commands/session_source.h"
#include "core/analysis/newmark.h"
#include "core/dsp/fft.h"
#include "core/hydro/wave_loading.h"
#include "core/model/frame_model.h"
#include "core/util/error.h"

namespace spud::cli {
namespace {

using nlohmann::json;

struct Station {
  Location at;
  std::string name, part;
};

int runWaves(const CliArgs& args, std::ostream& out, std::ostream& err) {
  const Session s = loadSessionOrRig(args);
  if (!s.rig.water) throw InputError("rig.water", "this rig stands in no water (use --rig prototype-franklin or prototype-elgin)");
  std::string seaName = args.option("sea", "");
  if (seaName.empty()) {
    const std::string n = args.option("rig", args.positionals().empty() ? "" : args.positionals().front()) + " " + s.rig.name;
    seaName = n.find("lgin") != std::string::npos ? "elgin" : "franklin";
  }
  const hydro::SeaState sea = hydro::seaStateByName(seaName, "--sea");
  const double duration = args.number("duration", 10800.0), dt = args.number("dt", 0.1), skip = args.number("skip", 300.0);
  const long seed = args.integer("seed", 1);
  if (!(dt > 0)) throw UsageError{"--dt must be positive"};
  if (!(skip >= 0)) throw UsageError{"--skip must not be negative"};
  if (!(duration > skip + 100 * dt)) throw UsageError{"--duration must exceed --skip by at least 100 steps"};
  if (duration / dt > 2e6) throw UsageError{"--duration / --dt gives more than 2e6 steps"};

  // Deck (hull centre) and the windward leg's nodes: S2 = nodes 1-6 (0-60 m, with the
  // spudcan springs), S1 = nodes 6-11 (60-120 m), node 6 their interface.
  std::vector<Station> st = {{Location::hull(), "deck", "hull"}};
  const LegSpec& leg = s.rig.legs.at(0);
  const FrameModel model = buildFrameModel(s.rig);
  for (const FrameNode& n : model.nodes()) {
    if (n.leg != 0 || n.height >= leg.length - 1e-9) continue;
    const double mid = 0.5 * leg.length;
    const std::string part = std::abs(n.height - mid) < 1e-9 ? "S1/S2 interface" : n.height < mid ? "S2" : "S1";
    std::ostringstream name;
    name << leg.id << " h=" << n.height << " m";
    st.push_back({Location::onLeg(0, n.height), name.str(), part});
  }
  std::vector<OutputSpec> outs;
  for (const Station& x : st) {
    outs.push_back(outputForQuantity("displacement_x", x.at, x.name));
    outs.push_back(outputForQuantity("acceleration_x", x.at, x.name));
  }

  const hydro::WaveLoading w(model, sea);
  const StructuralMatrices s0 = structuralMatrices(model);
  const StructuralMatrices sT = w.withHydrodynamicDamping(s0);

  // Time domain.
  const Eigen::Index steps = dsp::fastFftLength(static_cast<Eigen::Index>(std::ceil(duration / dt)));
  const hydro::WaveRecord rec = w.simulate(dt, steps, static_cast<std::uint64_t>(seed));
  const TimeResponse tr = newmark(sT, rec.P, {dt});
  const Eigen::MatrixXd y = evaluateOutputs(model, outs, tr);
  const Eigen::Index k0 = std::min<Eigen::Index>(steps - 1, static_cast<Eigen::Index>(std::ceil(skip / dt)));
  auto rmsOf = [&](Eigen::Index i) {
    const Eigen::VectorXd v = y.row(i).segment(k0, steps - k0).transpose();
    return std::sqrt((v.array() - v.mean()).square().mean());
  };

  // Frequency domain: S_y(w) = |H_y h|^2 S_eta on a fine grid over the wave band.
  const int lines = 3000;
  const double dW = (w.omegaMax() - w.omegaMin()) / (lines - 1);
  Eigen::VectorXd var = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(outs.size()));
  double deckPeak = 0, deckPeakW = 0;
  for (int i = 0; i < lines; ++i) {
    const double om = w.omegaMin() + i * dW;
    const Eigen::VectorXcd H = hydro::waveOutputTransfer(model, sT, w, outs, om);
    const double S = w.spectrum()(om), wt = (i == 0 || i == lines - 1) ? 0.5 * dW : dW;
    for (Eigen::Index o = 0; o < var.size(); ++o) var[o] += wt * std::norm(H[o]) * S;
    if (std::norm(H[0]) * S > deckPeak) deckPeak = std::norm(H[0]) * S, deckPeakW = om;
  }

  const hydro::DampedModes m0 = hydro::dampedModes(s0), mT = hydro::dampedModes(sT);
  const double predicted = hydro::oneModeDampingIncrease(s0, w.hydrodynamicDamping(), 0);
  const double etaStd = std::sqrt((rec.eta.segment(k0, steps - k0).array() - rec.eta.segment(k0, steps - k0).mean()).square().mean());

  json doc;
  doc["rig"] = s.rig.name;
  doc["sea"] = {{"name", sea.name}, {"Hs_m", sea.Hs}, {"Tp_s", sea.Tp}, {"gamma", sea.gamma},
                {"omega_peak_rad_s", w.spectrum().omegaPeak()}, {"normalisation_A", w.spectrum().normalisation()},
                {"band_rad_s", {w.omegaMin(), w.omegaMax()}}, {"Hs_from_band_m0_m", 4 * std::sqrt(w.elevationVariance())},
                {"Hs_from_record_m", 4 * etaStd}, {"water_depth_m", w.depth()}, {"components", rec.omega.size()}};
  json els = json::array();
  for (const hydro::WetElement& e : w.wetElements()) {
    const double yMid = model.nodes()[model.elements()[e.element].node1].y + 0.5 * (e.s0 + e.s1);
    const double sig = w.sigmaU(yMid);
    els.push_back({{"leg", s.rig.legs[e.leg].id}, {"element", "K" + std::to_string(e.legElement)},
                   {"multiplicity", e.multiplicity}, {"y_bottom_m", model.nodes()[model.elements()[e.element].node1].y},
                   {"wet_length_m", e.wetLength()}, {"y_mid_wet_m", yMid}, {"sigma_u_m_s", sig},
                   {"Kd_N_s_m2", e.dragFactor * sig}});
  }
  doc["elements"] = els;
  doc["damping"] = {{"mode1_omega_rad_s", m0.omegaN[0]}, {"zeta1_structural", m0.zeta[0]}, {"zeta1_with_hydro", mT.zeta[0]},
                    {"zeta1_increase", mT.zeta[0] - m0.zeta[0]}, {"zeta1_increase_one_mode_estimate", predicted},
                    {"zeta2_structural", m0.zeta[1]}, {"zeta2_with_hydro", mT.zeta[1]}};
  doc["time_domain"] = {{"dt_s", dt}, {"steps", steps}, {"skip_s", skip}, {"seed", seed}};
  doc["frequency_domain"] = {{"lines", lines}, {"deck_psd_peak_rad_s", deckPeakW}};
  json resp = json::array();
  for (size_t i = 0; i < st.size(); ++i) {
    const double td = rmsOf(2 * i), fd = std::sqrt(var[2 * i]), tda = rmsOf(2 * i + 1), fda = std::sqrt(var[2 * i + 1]);
    resp.push_back({{"location", st[i].name}, {"part", st[i].part},
                    {"displacement_rms_m", {{"time", td}, {"frequency", fd}, {"ratio", td / fd}}},
                    {"acceleration_rms_m_s2", {{"time", tda}, {"frequency", fda}, {"ratio", tda / fda}}}});
  }
  doc["responses"] = resp;

  if (args.flag("json")) {
    out << doc.dump(2) << "\n";
    return 0;
  }
  out << std::setprecision(4);
  out << s.rig.name << " in the " << sea.name << " sea: Hs " << sea.Hs << " m, Tp " << sea.Tp << " s, gamma " << sea.gamma
      << " (JONSWAP, wp " << w.spectrum().omegaPeak() << " rad/s, band " << w.omegaMin() << "-" << w.omegaMax()
      << " rad/s, depth " << w.depth() << " m)\n";
  out << "  Hs from the band's m0 " << 4 * std::sqrt(w.elevationVariance()) << " m, from the simulated record " << 4 * etaStd << " m\n";
  out << "Wet leg elements (sigma_U and K_d per physical leg at the middle of the wet part):\n";
  for (const json& e : els)
    out << "  " << std::setw(8) << e["leg"].get<std::string>() << " " << std::setw(3) << e["element"].get<std::string>()
        << "  y " << std::setw(5) << e["y_bottom_m"].get<double>() << " m +" << std::setw(4) << e["wet_length_m"].get<double>()
        << " m  sigma_U " << std::setw(7) << e["sigma_u_m_s"].get<double>() << " m/s  K_d " << std::setw(8)
        << e["Kd_N_s_m2"].get<double>() << " N s/m^2\n";
  out << "Mode 1 (" << m0.omegaN[0] << " rad/s): damping ratio " << m0.zeta[0] << " structural, " << mT.zeta[0]
      << " with hydrodynamic damping (+" << mT.zeta[0] - m0.zeta[0] << "; one-mode estimate +" << predicted << ")\n";
  out << "Response RMS, time domain (Newmark, " << steps << " x " << dt << " s, first " << skip
      << " s dropped) vs frequency domain (G S_F G^H):\n";
  out << "  " << std::left << std::setw(18) << "location" << std::setw(16) << "part" << std::right << std::setw(12)
      << "u time m" << std::setw(12) << "u freq m" << std::setw(8) << "ratio" << std::setw(12) << "a time" << std::setw(12)
      << "a freq" << std::setw(8) << "ratio" << "\n";
  for (const json& r : resp) {
    const json& d = r["displacement_rms_m"];
    const json& a = r["acceleration_rms_m_s2"];
    out << "  " << std::left << std::setw(18) << r["location"].get<std::string>() << std::setw(16) << r["part"].get<std::string>()
        << std::right << std::setw(12) << d["time"].get<double>() << std::setw(12) << d["frequency"].get<double>() << std::setw(8)
        << d["ratio"].get<double>() << std::setw(12) << a["time"].get<double>() << std::setw(12) << a["frequency"].get<double>()
        << std::setw(8) << a["ratio"].get<double>() << "\n";
  }
  (void)err;
  return 0;
}

const bool registered = registerCommand(
    {"waves", "prototype jack-up under JONSWAP waves: sigma_U, hydrodynamic damping, time vs frequency domain response",
     "waves SESSION_OR_RIG [--rig prototype-franklin|prototype-elgin] [--sea franklin|elgin] [--duration S] [--dt S] "
     "[--skip S] [--seed N] [--json]",
     {"json"}, {"rig", "sea", "duration", "dt", "skip", "seed"}, &runWaves});

}  // namespace
}  // namespace spud::cli
