#pragma once
// The identification problem a session poses, set up once for every front end: the
// substructure's sensors and reduced model, the unknowns and their bounds, the start
// (the rig's support_kr and Rayleigh damping), the objective settings of the session's
// identification block, and the checks of the data made before any computation (an
// excluded start shorter than five decay time constants, interface channels near their
// quantisation floor). `spudlab-cli identify` and the desktop application's
// Identification page both use it, so they cannot set the problem up differently.
#include <cstddef>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "acquisition/substructure/substructure_records.h"
#include "core/identification/identify.h"
#include "core/session/session.h"

namespace spud::acq {

// A record loaded for identification with its data-quality figures.
struct LoadedRecord {
  ident::SubstructureRecord record;
  // Per recorded channel: dB above its quantisation floor around the in-band modes
  // (channels not on a quantisation grid are left out).
  std::vector<std::pair<std::string, double>> quantisationSnrDb;
  std::vector<std::string> warnings;
};

class SessionIdentification {
 public:
  // Validates the identification block, the unknowns and the channels, and builds the
  // reduced substructure. Throws InputError naming the session field.
  explicit SessionIdentification(const Session& s);
  SessionIdentification(const SessionIdentification&) = delete;
  SessionIdentification& operator=(const SessionIdentification&) = delete;

  const Session& session() const { return session_; }
  const IdentificationSpec& spec() const { return *session_.identification; }
  const SubstructureSensors& sensors() const { return plan_; }
  const ident::ReducedSubstructure& model() const { return *reduced_; }
  const std::vector<ident::Unknown>& unknowns() const { return unknowns_; }
  const ident::SubstructureParameters& start() const { return start_; }
  // Substructure modes (Hz) inside the identification band at the start.
  const std::vector<double>& inBandModes() const { return inBandModes_; }
  // Checks of the settings against the rig (skip_seconds vs decay), one sentence each.
  const std::vector<std::string>& setupWarnings() const { return setupWarnings_; }

  // Options for `domain`: the session's band, samples and skip; the GA at its defaults.
  ident::IdentifyOptions options(ident::Domain domain) const;

  // Indices into session().dynamicTests of the records labelled in `labels` (all when
  // empty), in session order. Throws InputError("--records", ...) naming the session's
  // labels for a label it does not have, and when no record is left.
  std::vector<std::size_t> recordIndices(const std::set<std::string>& labels) const;

  // Imports, conditions and checks dynamic_tests[index].
  LoadedRecord load(std::size_t index) const;

 private:
  Session session_;
  SubstructureSensors plan_;
  std::unique_ptr<ident::ReducedSubstructure> reduced_;
  std::vector<ident::Unknown> unknowns_;
  ident::SubstructureParameters start_;
  std::vector<double> inBandModes_;
  std::vector<std::string> setupWarnings_;
};

}  // namespace spud::acq
