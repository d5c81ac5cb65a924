#pragma once
// The candidate unmodelled effects the diagnosis can add to a session's model (issue 8),
// named as in the virtual lab's catalogue. Each is a physical augmentation with one
// parameter: a rig change (joints, springs, masses, hull mass), a channel's own dynamics
// (a delay, a gyro's low-pass), or a sensor that sits elsewhere than the session says.
// Each declares the stages it can change, so that the diagnosis fits it where it is
// visible and checks it on the stages (and records) the fit never saw.
#include <complex>
#include <string>
#include <vector>

#include "core/model/rig.h"
#include "core/session/session.h"

namespace spud::diag {

enum class Stage { Static, Impact, Dynamic };
const char* toString(Stage s);

// One effect with its parameter (a candidate for a given channel where it acts on one).
struct Candidate {
  std::string effect;       // leg_support_joint, channel_skew, ...
  std::string channel;      // the channel it acts on ("" for rig effects)
  std::string parameter;    // kr, delay, gyro_lowpass_hz, mass, kx, offset, factor
  std::string unit;
  double start = 0.0, min = 0.0, max = 0.0;
  bool logScale = true;          // fitted as a logarithm (positive physical quantities)
  std::vector<Stage> stages;     // the stages it can change
  bool pinsSupportKr = false;    // in series with support_kr: the dynamic data see only the
                                 // series value, so support_kr is held at its static value
  bool changesSubstructure = false;  // the reduced substructure must be rebuilt per value
  // Its gain changes an interface input's magnitude, so the noise that input passes into
  // the residual depends on its value: the shaker fit weighs each term by its predicted
  // noise at the current value (dynamic_stage.cpp).
  bool scalesInputNoise = false;
  bool affects(Stage s) const;
  std::string name() const { return channel.empty() ? effect : effect + "(" + channel + ")"; }
};

struct NotTested {
  std::string effect, reason;
};

struct Library {
  std::vector<Candidate> candidates;
  std::vector<NotTested> notTested;
};

// The candidates for a session: `wanted` is "all" or a comma list of effect names
// (unknown names: InputError naming --effects and listing the known ones).
Library candidateLibrary(const Session& s, const std::string& wanted);

// The rig with the candidate's rig change at `value` (rig effects only; others: rig).
// sensor_mass puts `value` kg at every sensor location on the instrumented leg.
RigSpec applyToRig(const RigSpec& rig, const Candidate& c, double value, const Session& s);
// The channel locations with the candidate's sensor move (sensor_position only).
std::vector<ChannelSpec> applyToChannels(const std::vector<ChannelSpec>& channels, const Candidate& c, double value);
// The channel's own dynamics at circular frequency omega: measured = gain * true.
// 1 for channels the candidate does not act on.
std::complex<double> channelGain(const Candidate& c, double value, const ChannelSpec& channel, double omega);

// Where on the rig the candidate acts, in words ("the support joints at the bottom of the
// legs", "channel CH5's own acquisition", ...): the location of the gap once a hypothesis
// explains it.
std::string whereItActs(const Candidate& c, const Session& s);

std::vector<std::string> effectNames();

}  // namespace spud::diag
