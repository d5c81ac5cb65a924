#pragma once
// One shaker record as identification sees it: SI signals on a common time base.
#include <Eigen/Core>
#include <string>

namespace spud::ident {

struct SubstructureRecord {
  std::string label;
  double sampleRate = 0.0;     // Hz
  Eigen::MatrixXd interface;   // 3 x N: acceleration_x, acceleration_y (m/s^2), angular acceleration (rad/s^2)
  Eigen::MatrixXd internal;    // outputs x N: measured internal accelerations (m/s^2)
  Eigen::VectorXd force;       // hull force (N), empty if not recorded
  // Optional (empty: not known), per channel (interface 3, then internal): the recording's
  // quantisation step in the record's units before any differentiation, 0 where the
  // values lie on no grid. When `gyroDifferentiated`, interface channel 2 was recorded as
  // angular velocity (its step in rad/s) and differentiated, so its quantisation noise PSD
  // grows as omega^2.
  Eigen::VectorXd quantisationStep;
  bool gyroDifferentiated = false;
  // Optional (empty: not known), per channel as quantisationStep: the RMS of white noise
  // known to lie on the channel, as in a numerical study that adds it.
  Eigen::VectorXd whiteNoiseRms;
};

// Channel c of a record, as the spectra order them: the interface's three, then the
// internal outputs. A strided view of the row, no copy.
inline Eigen::Ref<const Eigen::RowVectorXd, 0, Eigen::InnerStride<>> channelRow(const SubstructureRecord& r, Eigen::Index c) {
  return c < 3 ? r.interface.row(c) : r.internal.row(c - 3);
}

// Throws InputError naming `where` if the record cannot be used: mismatched lengths,
// fewer than `samples`, non-finite samples.
void validateRecord(const SubstructureRecord& r, Eigen::Index samples, const std::string& where);

}  // namespace spud::ident
