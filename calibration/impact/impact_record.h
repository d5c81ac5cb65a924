#pragma once
// One impact (hammer) test record as the impact analysis takes it: the response
// channels as an Eigen matrix and, when the hammer was instrumented, its force channel.
// The importer (oscilloscope CSV, acquisition/scope) is not a dependency of the
// analysis; the CLI converts its records into this.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace spud::cal {

struct ImpactRecord {
  std::string source;                   // file name, for messages
  double sampleRate = 0.0;              // Hz
  Eigen::MatrixXd responses;            // samples x channels (accelerometers, any unit)
  std::vector<std::string> channelNames;
  std::optional<Eigen::VectorXd> force; // hammer force (N or V), same samples
};

}  // namespace spud::cal
