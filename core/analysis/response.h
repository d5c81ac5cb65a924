#pragma once
// Response quantities at chosen nodes: linear displacement/velocity/acceleration in x or
// y, angular velocity and angular acceleration (thesis: "several response quantities").
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/model/frame_model.h"

namespace spud {

enum class Derivative { Displacement = 0, Velocity = 1, Acceleration = 2 };

struct OutputSpec {
  Location at;
  Component component = Component::U;
  Derivative derivative = Derivative::Acceleration;
  std::string label;
};

// The output a session channel measures ("acceleration_x" -> U acceleration,
// "angular_velocity" -> Theta velocity, ...). Throws InputError for force/voltage.
OutputSpec outputForQuantity(const std::string& quantity, const Location& at, const std::string& field);

// Rows selecting each output's component from the model DOFs (derivative not applied).
Eigen::MatrixXd outputSelectors(const FrameModel& model, const std::vector<OutputSpec>& outputs);

// Time histories of free-DOF displacement, velocity and acceleration, one column per
// time step (column 0 is the initial state).
struct TimeResponse {
  double dt = 0.0;
  Eigen::MatrixXd u, v, a;
  const Eigen::MatrixXd& of(Derivative d) const { return d == Derivative::Displacement ? u : d == Derivative::Velocity ? v : a; }
};

// Output histories (outputs x steps).
Eigen::MatrixXd evaluateOutputs(const FrameModel& model, const std::vector<OutputSpec>& outputs, const TimeResponse& r);

}  // namespace spud
