// Which model mode a measured impact peak belongs to, followed by its shape while an
// effect changes the rig. Pairing by frequency alone at every rig a fit tries lets the fit
// move one mode away and another onto the peak: with a translational support spring of
// 183 kN/m the aft leg's mode sat at the fore leg's 241.25 Hz peak, the impact stage took
// the peak as matched, and the spring was fitted 9% soft (at the truth, 200 kN/m, the fore
// leg's mode is on the peak). A peak keeps the mode whose shape matches the one it was
// paired with at the session's rig (MAC, the usual pairing in model updating), so a fit
// has to move that mode.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "calibration/diagnosis/diagnosis_internal.h"
#include "core/analysis/modal.h"
#include "core/model/frame_model.h"

namespace spud::diag::detail {

namespace {

// Points per leg where the shapes are compared (both translations): enough to tell the
// low bending modes of different legs and of the hull apart.
constexpr int kStationsPerLeg = 16;

// A peak is paired only with a mode within an octave of it, or with the nearest mode when
// none is; only those modes' shapes are computed at each rig a fit tries.
constexpr double kPairingRange = 2.0;

bool withinRange(double modeHz, double peakHz) { return modeHz >= peakHz / kPairingRange && modeHz <= peakHz * kPairingRange; }

Eigen::Index nearestMode(const Eigen::VectorXd& hz, double peakHz) {
  Eigen::Index k = 0;
  (hz.array() - peakHz).abs().minCoeff(&k);
  return k;
}

}  // namespace

std::vector<Location> shapeStations(const RigSpec& rig) {
  std::vector<Location> out{Location::hull()};
  for (int l = 0; l < static_cast<int>(rig.legs.size()); ++l)
    for (int i = 1; i <= kStationsPerLeg; ++i) out.push_back(Location::onLeg(l, rig.legs[static_cast<size_t>(l)].length * i / (kStationsPerLeg + 1)));
  return out;
}

SampledModes sampledModes(const RigSpec& rig, const std::vector<Location>& stations, const std::vector<double>& peaksHz) {
  const FrameModel model = buildFrameModel(rig);
  const SelectedModes modes = selectedModes(model, [&](const Eigen::VectorXd& omega) {
    const Eigen::VectorXd hz = omega / (2.0 * std::numbers::pi);
    std::vector<Eigen::Index> out;
    for (double p : peaksHz) {
      out.push_back(nearestMode(hz, p));
      for (Eigen::Index k = 0; k < hz.size(); ++k)
        if (withinRange(hz[k], p)) out.push_back(k);
    }
    return out;
  });
  Eigen::MatrixXd pick(2 * static_cast<Eigen::Index>(stations.size()), model.dofCount());
  for (size_t i = 0; i < stations.size(); ++i) {
    pick.row(2 * static_cast<Eigen::Index>(i)) = model.selector(stations[i], Component::U);
    pick.row(2 * static_cast<Eigen::Index>(i) + 1) = model.selector(stations[i], Component::V);
  }
  return {modes.omega / (2.0 * std::numbers::pi), modes.selected, pick * modes.phi};
}

void pairPeaksWithModes(StageData& d, const RigSpec& sessionRig) {
  std::vector<double> peaks;
  for (const cal::FrequencyMeasurement& m : d.frequencies) peaks.push_back(m.frequency);
  d.shapeStations = shapeStations(sessionRig);
  const SampledModes sm = sampledModes(sessionRig, d.shapeStations, peaks);
  d.peakShapes.clear();
  for (double p : peaks) {
    const Eigen::Index k = nearestMode(sm.frequencyHz, p);
    const auto at = std::find(sm.selected.begin(), sm.selected.end(), k);
    d.peakShapes.push_back(sm.shapes.col(at - sm.selected.begin()));
  }
}

Eigen::Index pairedMode(const SampledModes& sm, const Eigen::VectorXd& reference, double peakHz) {
  const Eigen::Index nearest = nearestMode(sm.frequencyHz, peakHz);
  Eigen::Index best = nearest;
  double bestMac = -1.0;
  const double rr = reference.squaredNorm();
  for (size_t j = 0; j < sm.selected.size(); ++j) {
    const Eigen::Index k = sm.selected[j];
    if (k != nearest && !withinRange(sm.frequencyHz[k], peakHz)) continue;
    const auto shape = sm.shapes.col(static_cast<Eigen::Index>(j));
    const double dot = shape.dot(reference), ss = shape.squaredNorm();
    const double mac = ss > 0.0 && rr > 0.0 ? dot * dot / (ss * rr) : 0.0;
    if (mac > bestMac) bestMac = mac, best = k;
  }
  return best;
}

}  // namespace spud::diag::detail
