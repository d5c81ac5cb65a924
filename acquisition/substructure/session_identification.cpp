#include "acquisition/substructure/session_identification.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/dsp/quantisation.h"
#include "core/session/session_model.h"
#include "core/util/error.h"

namespace spud::acq {

SessionIdentification::SessionIdentification(const Session& s) : session_(s) {
  if (!s.identification) throw InputError("session.json", "the session has no identification block");
  const IdentificationSpec& id = *s.identification;
  for (const UnknownBounds& b : id.unknowns) unknowns_.push_back({b.name, b.min, b.max});
  ident::validateUnknowns(unknowns_);
  plan_ = planSubstructureSensors(s);
  const FrameModel frame = buildSessionModel(s);
  reduced_ = std::make_unique<ident::ReducedSubstructure>(frame, id.substructure.leg, id.substructure.interfaceHeight,
                                                          internalOutputs(s, plan_));
  start_.supportKr = s.rig.legs[id.substructure.leg].support.kr.value_or(0.0);
  if (s.rig.damping.type == DampingSpec::Type::Rayleigh) start_.alpha = s.rig.damping.alpha, start_.beta = s.rig.damping.beta;

  // The excluded start must cover ~5 decay time constants of every mode near the band:
  // the fitness cannot model the unknown initial state's free decay.
  const Eigen::VectorXd f = reduced_->frequenciesHz(start_);
  for (Eigen::Index k = 0; k < f.size(); ++k) {
    if (f[k] >= id.bandLowHz && f[k] <= id.bandHighHz) inBandModes_.push_back(f[k]);
    if (f[k] < id.bandLowHz * 0.8 || f[k] > id.bandHighHz * 1.5) continue;
    const double w = 2 * M_PI * f[k];
    const double tau = 2.0 / (start_.alpha + start_.beta * w * w);
    if (id.skipSeconds < 5 * tau) {
      std::ostringstream m;
      m << "skip_seconds " << id.skipSeconds << " s is shorter than 5 decay time constants (" << 5 * tau
        << " s) of the substructure mode at " << f[k] << " Hz with the rig's damping";
      setupWarnings_.push_back(m.str());
    }
  }
}

ident::IdentifyOptions SessionIdentification::options(ident::Domain domain) const {
  const IdentificationSpec& id = spec();
  ident::IdentifyOptions opt;
  opt.domain = domain;
  opt.objective.bandLowHz = id.bandLowHz;
  opt.objective.bandHighHz = id.bandHighHz;
  opt.objective.samples = id.samples;
  opt.objective.skipSeconds = id.skipSeconds;
  opt.objective.noiseBeginSeconds = id.noiseBeginSeconds;
  opt.objective.noiseEndSeconds = id.noiseEndSeconds;
  return opt;
}

std::vector<std::size_t> SessionIdentification::recordIndices(const std::set<std::string>& labels) const {
  return shakerRecordIndices(session_, labels);
}

// Each channel's PSD around the substructure's in-band modes against its own quantisation
// floor (thesis trap 3, errors in variables): where the interface inputs are only a few dB
// above it, their noise passes through the resonance of the simulated transfer and the fit
// answers with more damping. Warns below 20 dB on an interface channel.
LoadedRecord SessionIdentification::load(std::size_t index) const {
  LoadedRecord out;
  std::vector<RecordedChannel> recorded;
  out.record = loadSubstructureRecord(session_, index, plan_, &recorded);
  const ident::SubstructureRecord& rec = out.record;
  const IdentificationSpec& id = spec();
  const Eigen::Index first = static_cast<Eigen::Index>(std::llround(id.skipSeconds * rec.sampleRate));
  const Eigen::Index n = std::min<Eigen::Index>(id.samples, rec.interface.cols()) - first;
  if (inBandModes_.empty() || n < 1024) return out;
  for (std::size_t c = 0; c < recorded.size(); ++c) {
    const Eigen::VectorXd x = recorded[c].values.segment(first, n);
    const double step = rec.quantisationStep[static_cast<Eigen::Index>(c)];
    if (!(step > 0.0)) continue;  // not on a grid: nothing to say
    double worst = std::numeric_limits<double>::infinity();
    for (double fm : inBandModes_) worst = std::min(worst, dsp::snrAboveQuantisationDb(x, rec.sampleRate, step, 0.98 * fm, 1.02 * fm));
    if (!std::isfinite(worst)) continue;
    out.quantisationSnrDb.emplace_back(recorded[c].channel, worst);
    if (c < 3 && worst < 20.0) {
      std::ostringstream m;
      m << rec.label << ": around the substructure mode at " << std::llround(inBandModes_.front()) << " Hz the interface channel "
        << recorded[c].channel << " is only " << std::llround(worst)
        << " dB above its quantisation floor; the noise on the interface inputs leaves the damping poorly determined (with "
           "--noise-compensation off it also biases the damping upward, and support_kr in the time domain). Use a finer "
           "vertical range or band-pass the channel before the scope.";
      out.warnings.push_back(m.str());
    }
  }
  return out;
}

}  // namespace spud::acq
