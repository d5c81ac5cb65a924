#include "core/identification/prototype_substructure.h"

#include <algorithm>
#include <cmath>

#include "core/analysis/newmark.h"
#include "core/dsp/fft.h"
#include "core/hydro/wave_loading.h"
#include "core/util/error.h"
#include "core/util/rng.h"

namespace spud::ident {
namespace {

constexpr double kInterfaceHeight = 60.0;

Eigen::Index internalIndex(const Substructure& sub, int dof) {
  const auto& r = sub.internalDofs();
  const auto it = std::find(r.begin(), r.end(), dof);
  return it == r.end() ? -1 : static_cast<Eigen::Index>(it - r.begin());
}

int singleDof(const DofExpr& e) { return e.size() == 1 && e.front().coeff == 1.0 ? e.front().dof : -1; }

}  // namespace

PrototypeCase prototypeSubstructure2(PrototypeFoundation foundation) {
  RigSpec rig = prototypeRig(foundation);
  FrameModel model = buildFrameModel(rig);
  StructuralMatrices s = structuralMatrices(model);
  Substructure sub = Substructure::onLeg(model, s, 0, 0.0, kInterfaceHeight);
  PrototypeCase c{rig, model, s, sub, 0.0, -1, 0.0, {}, {}};
  if (!rig.legs[0].support.kr || !(*rig.legs[0].support.kr > 0.0))
    throw InputError("prototype substructure 2", "the windward leg's support has no rotational spring to identify");
  c.supportKr = *rig.legs[0].support.kr;
  c.beta = rig.damping.beta;
  for (const FrameSpring& sp : c.model.springs())
    if (sp.leg == 0 && sp.label.size() > 3 && sp.label.substr(sp.label.size() - 3) == " kr" && sp.label.rfind("support", 0) == 0)
      c.krDof = internalIndex(c.sub, singleDof(sp.a));
  if (c.krDof < 0) throw InputError("prototype substructure 2", "the support rotation is not an internal DOF of the substructure");
  c.loaded.assign(static_cast<size_t>(c.sub.nr()), false);
  for (const FrameNode& n : c.model.nodes()) {
    if (n.leg != 0 || n.height >= kInterfaceHeight - 1e-9) continue;
    const Eigen::Index u = internalIndex(c.sub, singleDof(n.dof[0]));
    if (u < 0 || std::find(c.measured.begin(), c.measured.end(), u) != c.measured.end()) continue;
    c.measured.push_back(u);
    c.loaded[static_cast<size_t>(u)] = true;
  }
  std::sort(c.measured.begin(), c.measured.end());
  return c;
}

Substructure substructureAtKr(const PrototypeCase& c, double kr) {
  if (!(kr > 0.0) || !std::isfinite(kr)) throw NumericalError("prototype substructure: support_kr must be positive, got " + std::to_string(kr));
  Substructure s = c.sub;
  const double dk = kr - c.supportKr;
  s.Krr(c.krDof, c.krDof) += dk;
  s.Crr(c.krDof, c.krDof) += c.beta * dk;
  return s;
}

PrototypeRecord simulatePrototypeRecord(const PrototypeCase& c, const hydro::SeaState& sea, double dt, Eigen::Index steps,
                                        Eigen::Index spinUp, double noisePct, std::uint64_t seed) {
  const hydro::WaveLoading waves(c.model, sea);
  hydro::WaveRecord w = waves.simulate(dt, spinUp + steps, seed);
  for (const FrameNode& n : c.model.nodes())  // lumped: no nodal moments
    for (const DofTerm& t : n.dof[2]) w.P.row(t.dof).setZero();
  const TimeResponse full = newmark(c.matrices, w.P, {dt});
  PrototypeRecord r;
  r.dt = dt;
  r.interface.resize(c.sub.nj(), steps);
  for (Eigen::Index j = 0; j < c.sub.nj(); ++j) r.interface.row(j) = full.a.row(c.sub.interfaceDofs()[static_cast<size_t>(j)]).tail(steps);
  r.internal.resize(static_cast<Eigen::Index>(c.measured.size()), steps);
  for (size_t m = 0; m < c.measured.size(); ++m)
    r.internal.row(static_cast<Eigen::Index>(m)) = full.a.row(c.sub.internalDofs()[static_cast<size_t>(c.measured[m])]).tail(steps);
  r.loads.resize(c.sub.nr(), steps);
  for (Eigen::Index i = 0; i < c.sub.nr(); ++i) r.loads.row(i) = w.P.row(c.sub.internalDofs()[static_cast<size_t>(i)]).tail(steps);
  if (noisePct > 0.0) {
    Rng rng(seed * 7919ULL + 17ULL);
    auto addNoise = [&](Eigen::MatrixXd& x) {
      for (Eigen::Index i = 0; i < x.rows(); ++i) {
        const double sigma = noisePct / 100.0 * std::sqrt(x.row(i).squaredNorm() / static_cast<double>(x.cols()));
        for (Eigen::Index k = 0; k < x.cols(); ++k) x(i, k) += sigma * rng.normal();
      }
    };
    addNoise(r.interface);
    addNoise(r.internal);
  }
  return r;
}

double prototypeFitness(const PrototypeCase& c, const PrototypeRecord& r, double kr, const PrototypeFit& fit) {
  OutputOnlyOptions o;
  o.dt = r.dt;
  o.measured = c.measured;
  o.loaded = c.loaded;
  o.correct = fit.correct;
  const Eigen::MatrixXd sim = outputOnlyResponse(substructureAtKr(c, kr), r.interface, r.internal, o);
  const Eigen::Index steps = r.internal.cols(), n = steps - fit.skip, nfft = dsp::fastFftLength(2 * steps);
  if (n < 16) throw InputError("prototype record", "the skip leaves fewer than 16 samples");
  const double df = 1.0 / (r.dt * static_cast<double>(nfft));
  const auto kLo = static_cast<Eigen::Index>(std::ceil(fit.bandLowHz / df)), kHi = static_cast<Eigen::Index>(std::floor(fit.bandHighHz / df));
  auto band = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXcd X = dsp::rfft(x, nfft);
    X.head(std::min(kLo, X.size())).setZero();
    if (kHi + 1 < X.size()) X.tail(X.size() - kHi - 1).setZero();
    return Eigen::VectorXd(dsp::irfft(X, nfft).head(steps).tail(n));
  };
  double sum = 0.0;
  for (Eigen::Index i = 0; i < sim.rows(); ++i) {
    const Eigen::VectorXd m = band(r.internal.row(i).transpose()), s = band(sim.row(i).transpose());
    sum += (m - s).squaredNorm() / (m.squaredNorm() / static_cast<double>(n));
  }
  return 1.0 / (1e-6 + sum);
}

}  // namespace spud::ident
