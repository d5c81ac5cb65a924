#include "core/analysis/response.h"

#include "core/util/error.h"

namespace spud {

OutputSpec outputForQuantity(const std::string& q, const Location& at, const std::string& field) {
  OutputSpec o;
  o.at = at;
  o.label = q;
  if (q == "acceleration_x") o.component = Component::U, o.derivative = Derivative::Acceleration;
  else if (q == "acceleration_y") o.component = Component::V, o.derivative = Derivative::Acceleration;
  else if (q == "displacement_x") o.component = Component::U, o.derivative = Derivative::Displacement;
  else if (q == "angular_velocity") o.component = Component::Theta, o.derivative = Derivative::Velocity;
  else if (q == "angular_acceleration") o.component = Component::Theta, o.derivative = Derivative::Acceleration;
  else throw InputError(field, "'" + q + "' is not a structural response the model can predict");
  return o;
}

Eigen::MatrixXd outputSelectors(const FrameModel& model, const std::vector<OutputSpec>& outputs) {
  Eigen::MatrixXd S(static_cast<Eigen::Index>(outputs.size()), model.dofCount());
  for (size_t i = 0; i < outputs.size(); ++i) S.row(static_cast<Eigen::Index>(i)) = model.selector(outputs[i].at, outputs[i].component);
  return S;
}

Eigen::MatrixXd evaluateOutputs(const FrameModel& model, const std::vector<OutputSpec>& outputs, const TimeResponse& r) {
  const Eigen::MatrixXd S = outputSelectors(model, outputs);
  Eigen::MatrixXd y(S.rows(), r.a.cols());
  for (Eigen::Index i = 0; i < S.rows(); ++i) y.row(i) = S.row(i) * r.of(outputs[static_cast<size_t>(i)].derivative);
  return y;
}

}  // namespace spud
