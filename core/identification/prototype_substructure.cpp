#include "core/identification/prototype_substructure.h"

#include "core/hydro/jonswap.h"

namespace spud::ident {
namespace {

std::vector<Location> internalStations(const RigSpec& rig) {
  std::vector<Location> out;
  const FrameModel coarse = buildFrameModel(rig);
  for (const FrameNode& n : coarse.nodes())
    if (n.leg == 0 && n.height > 1e-9 && n.height < PrototypeSubstructure2::kInterfaceHeight - 1e-9)
      out.push_back(Location::onLeg(0, n.height));
  return out;
}

}  // namespace

PrototypeSubstructure2::PrototypeSubstructure2()
    : rig(prototypeRig(PrototypeFoundation::Franklin)),
      stations(internalStations(rig)),
      model(buildFrameModel(rig, stations)),
      matrices(structuralMatrices(model)),
      truth{*rig.legs[0].support.kr, rig.damping.alpha, rig.damping.beta} {
  for (const Location& at : stations) internal.push_back(outputForQuantity("acceleration_x", at, "internal"));
}

SubstructureRecord PrototypeSubstructure2::record(const WaveRecordOptions& o) const {
  return synthesizeWaveRecord(model, matrices, hydro::franklinSea(), 0, kInterfaceHeight, internal, o);
}

ReducedSubstructure PrototypeSubstructure2::reduced() const { return ReducedSubstructure(model, 0, kInterfaceHeight, internal); }

ObjectiveOptions prototypeObjectiveOptions() {
  ObjectiveOptions o;
  o.bandLowHz = 0.04;
  o.bandHighHz = 3.0;
  o.skipSeconds = 30.0;
  o.endTrimSeconds = 5.0;
  return o;
}

}  // namespace spud::ident
