#pragma once
// The virtual lab: runs a case (vlab_case.h) on the truth model (truth_model.h) and
// writes a complete v1 session (../shared/spec/session-v1.md) plus a separate truth.json
// that alone records the unmodelled effects and the measurement chain's settings.
//
// Time base of a record: the simulation starts from rest at s = 0; scope sample k is at
// s = preroll + k T (preroll = the anti-alias kernel's half-width, 24 T, with no load);
// the drive or hammer starts `pretrigger` seconds after the first sample, and the file's
// time axis puts the trigger at t = 0 (first sample at -pretrigger).
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "tools/virtual_lab/truth_model.h"
#include "tools/virtual_lab/vlab_case.h"

namespace spud::vlab {

// A record's clean physical signals (SI) as the sensors deliver them to the scope: after
// sensor dynamics, channel skew and the anti-alias filter, before volts, noise, offset
// and quantisation. One row per channel of `channels`.
struct CleanRecord {
  std::string record;  // relative path in the session
  std::vector<std::string> channels;
  Eigen::MatrixXd si;
  double sampleInterval = 0.0;
  double startTime = 0.0;
};

class VirtualLab {
 public:
  explicit VirtualLab(VlabCase c);

  const VlabCase& config() const { return case_; }
  const TruthModel& truth() const { return truth_; }

  // Clean signals of session channels `channels` (indices into session.channels) for a
  // horizontal hull force given as a function of the simulation time, sampled at `rateHz`,
  // `points` samples; internal step 1/(oversampling rateHz).
  template <class Force>
  Eigen::MatrixXd simulate(const Force& force, double rateHz, int points, const std::vector<int>& channels,
                           int oversampling = 0) const {
    const double T = 1.0 / rateHz, h = T / (oversampling > 0 ? oversampling : case_.oversampling);
    const auto n = static_cast<Eigen::Index>(std::ceil((preroll(rateHz) * 2 + points * T) / h)) + 2;
    Eigen::VectorXd f(n);
    for (Eigen::Index i = 0; i < n; ++i) f[i] = force(i * h);
    return simulateSampled(f, h, rateHz, points, channels);
  }
  // Same with the force already sampled at the internal step h (f[i] at s = i h).
  Eigen::MatrixXd simulateSampled(const Eigen::VectorXd& f, double h, double rateHz, int points,
                                  const std::vector<int>& channels) const;

  // The pre-roll before the first scope sample (s).
  static double preroll(double rateHz) { return 24.0 / rateHz; }

  // Hull compliance with the supports blocked (legs test), m/N.
  double legsCompliance() const;

  // Writes the session into `sessionDir` (atomically: a sibling temporary folder renamed
  // into place; a non-empty existing folder is refused with InputError unless
  // `overwrite`) and the truth into `truthPath` (must lie outside the session). Returns
  // the truth document; fills `clean` with every record's clean signals when given.
  nlohmann::json writeSession(const std::filesystem::path& sessionDir, const std::filesystem::path& truthPath,
                              bool overwrite, std::vector<CleanRecord>* clean = nullptr) const;

 private:
  VlabCase case_;
  TruthModel truth_;
  Eigen::VectorXd hullLoad_;
};

// The manifest (session.json) of a case: nominal rig, channels, identification and the
// file lists of the tests the case asks for. Never mentions an effect.
nlohmann::json sessionManifest(const VlabCase& c);

}  // namespace spud::vlab
