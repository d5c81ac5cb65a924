#pragma once
// How far a recorded channel stands above its own quantisation floor. An 8-bit scope sets
// each channel's vertical scale from the largest content (for the 1:210 rig: the sway mode
// and the leg modes near 255-290 Hz), so a frequency range where the structure barely
// moves (the substructure's own fixed-interface mode, where the coupled leg is near an
// antiresonance) can sit only a few dB above the steps' white floor. Noise on the
// interface inputs there biases any fit that simulates from them (errors in variables).
#include <Eigen/Core>

namespace spud::dsp {

// The vertical step of a quantised record: the smallest spacing of its distinct values,
// when (nearly) every spacing is a whole multiple of it and there are at most 65536
// levels; 0 when the values lie on no such grid (high-resolution or floating exports).
double quantisationStep(const Eigen::Ref<const Eigen::VectorXd>& x);

// Mean Welch PSD of x (Hann, `segment` samples) over [lowHz, highHz] divided by the white
// floor of a uniform quantisation error of that step, q^2 / (6 fs) one-sided, in dB.
// NaN when step <= 0 or the range holds no line.
double snrAboveQuantisationDb(const Eigen::Ref<const Eigen::VectorXd>& x, double sampleRate, double step, double lowHz,
                              double highHz, Eigen::Index segment = 1024);

}  // namespace spud::dsp
