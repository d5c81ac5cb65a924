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
};

// Throws InputError naming `where` if the record cannot be used: mismatched lengths,
// fewer than `samples`, non-finite samples.
void validateRecord(const SubstructureRecord& r, Eigen::Index samples, const std::string& where);

}  // namespace spud::ident
