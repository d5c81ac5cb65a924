#pragma once
// The session's shaker records as the substructure analyses (identification, diagnosis)
// see them: which channels are the interface inputs, the internal outputs and the hull
// force, and each record imported, conditioned and put on one time base in SI units.
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "core/analysis/response.h"
#include "core/identification/record.h"
#include "core/session/session.h"

namespace spud::acq {

// Channels of the session that the substructure needs: interface and internal sensors.
struct SubstructureSensors {
  int interfaceChannel[3] = {-1, -1, -1};  // acceleration_x, acceleration_y, angular_(velocity|acceleration)
  bool gyro = false;                       // interface rotation measured as angular velocity
  std::vector<int> internal;               // acceleration_x channels below the interface (session channel indices)
  int force = -1;                          // the hull force channel, -1 if none
};

// Throws InputError("session.json channels", ...) when an interface quantity or every
// internal sensor is missing. The session must have an identification block.
SubstructureSensors planSubstructureSensors(const Session& s);

// The internal sensors as model outputs (horizontal accelerations at their locations).
std::vector<OutputSpec> internalOutputs(const Session& s, const SubstructureSensors& plan);

// A substructure channel as recorded (SI, DC removed, the gyro before differentiation),
// for checks of the raw data such as its quantisation floor.
struct RecordedChannel {
  std::string channel;
  Eigen::VectorXd values;
};

// Imports dynamic_tests[index]: DC removed over the whole record, the gyro
// differentiated spectrally to angular acceleration. Throws the importer's InputErrors.
// `recorded` (optional) receives the interface channels, then the internal ones, as recorded.
ident::SubstructureRecord loadSubstructureRecord(const Session& s, std::size_t index, const SubstructureSensors& plan,
                                                 std::vector<RecordedChannel>* recorded = nullptr);

// Indices into s.dynamicTests of the records labelled in `labels` (all when empty), in
// session order. Throws InputError("--records", ...) naming the session's labels for a
// label it does not have, and when no record is left.
std::vector<std::size_t> shakerRecordIndices(const Session& s, const std::set<std::string>& labels);

}  // namespace spud::acq
