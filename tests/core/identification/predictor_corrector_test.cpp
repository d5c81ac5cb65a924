// Issue 6, thesis section 3.1.1: the output-only predictor-corrector on the prototype's
// substructure 2 (the windward leg's submerged lower half under waves, loads unknown).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <Eigen/Eigenvalues>

#include "core/identification/prototype_substructure.h"

using namespace spud;
using namespace spud::ident;

namespace {

const PrototypeCase& proto() {
  static const PrototypeCase c = prototypeSubstructure2();
  return c;
}

// The kr of the best fitness on a log grid of +-`span` around the truth, refined by golden section.
double bestKr(const PrototypeRecord& r, Eigen::Index skip, bool correct, double span = 2.0, const PrototypeCase& c = proto()) {
  PrototypeFit fit;
  fit.skip = skip;
  fit.correct = correct;
  double lo = std::log(c.supportKr / span), hi = std::log(c.supportKr * span);
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  auto f = [&](double x) { return -prototypeFitness(c, r, std::exp(x), fit); };
  // Coarse scan, then golden section around the best point.
  int best = 0;
  double fb = 1e300;
  for (int i = 0; i <= 20; ++i) {
    const double v = f(lo + (hi - lo) * i / 20.0);
    if (v < fb) fb = v, best = i;
  }
  const double step = (hi - lo) / 20.0;
  double a = lo + (best - 1) * step, b = lo + (best + 1) * step;
  for (int it = 0; it < 40; ++it) {
    const double x1 = b - g * (b - a), x2 = a + g * (b - a);
    if (f(x1) < f(x2)) b = x2; else a = x1;
  }
  return std::exp(0.5 * (a + b));
}

}  // namespace

TEST(PredictorCorrector, TheSubstructureWithTheTrueLoadsReproducesTheCompleteJackUp) {
  const PrototypeCase& c = proto();
  EXPECT_EQ(c.measured.size(), 5u);
  const PrototypeRecord r = simulatePrototypeRecord(c, hydro::franklinSea(), 0.1, 2048, 0, 0.0, 3);
  const SubstructureRun run = runSubstructure(c.sub, r.interface, r.dt, SubstructureMethod::Direct, &r.loads);
  double err = 0.0, ref = 0.0;
  for (size_t m = 0; m < c.measured.size(); ++m) {
    err = std::max(err, (run.internal.a.row(c.measured[m]) - r.internal.row(static_cast<Eigen::Index>(m))).cwiseAbs().maxCoeff());
    ref = std::max(ref, r.internal.row(static_cast<Eigen::Index>(m)).cwiseAbs().maxCoeff());
  }
  std::cout << "[prototype] substructure with the true loads: max error " << err << " of " << ref << " m/s^2\n";
  EXPECT_LT(err, 1e-8 * ref);
}

TEST(PredictorCorrector, RecoversTheSupportFixityWhereIgnoringTheLoadsCannot) {
  const PrototypeCase& c = proto();
  const PrototypeRecord r = simulatePrototypeRecord(c, hydro::franklinSea(), 0.1, 4096, 600, 0.0, 5);
  const Eigen::Index skip = 300;  // 30 s
  const double plain = bestKr(r, skip, false), pc = bestKr(r, skip, true);
  std::cout << "[prototype] support kr truth " << c.supportKr << ": loads ignored " << plain << " (" << 100 * (plain / c.supportKr - 1)
            << "%), predictor-corrector " << pc << " (" << 100 * (pc / c.supportKr - 1) << "%)\n";
  EXPECT_LT(std::abs(pc / c.supportKr - 1.0), 0.005);
  EXPECT_GT(std::abs(plain / c.supportKr - 1.0), 0.05);
}

TEST(PredictorCorrector, Explore) {
  PrototypeCase c = prototypeSubstructure2();
  // also the internal rotations measured (unloaded)
  for (const FrameNode& n : c.model.nodes()) {
    if (n.leg != 0 || n.height >= 60.0 - 1e-9 || n.dof[2].size() != 1) continue;
    const auto& rr = c.sub.internalDofs();
    const auto it = std::find(rr.begin(), rr.end(), n.dof[2].front().dof);
    if (it != rr.end()) c.measured.push_back(it - rr.begin());
  }
  std::cout << "measured " << c.measured.size() << "\n";
  {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(c.sub.Krr, c.sub.Mrr);
    std::cout << "fixed-interface Hz:";
    for (int i = 0; i < 6; ++i) std::cout << " " << std::sqrt(es.eigenvalues()[i]) / (2 * 3.14159265);
    std::cout << "\n";
  }
  for (double hi : {3.0}) for (double noise : {0.5, 1.0, 2.0, 5.0, -5.0}) {
    PrototypeRecord r = simulatePrototypeRecord(c, hydro::franklinSea(), 0.1, 4096, 600, std::abs(noise), 5);
    if (noise < 0) r.interface = simulatePrototypeRecord(c, hydro::franklinSea(), 0.1, 4096, 600, 0.0, 5).interface;  // internal noise only
    PrototypeFit f; f.bandHighHz = hi;
    for (bool corr : {false, true}) {
      f.correct = corr;
      double best = 0, bk = 0;
      for (int i = -20; i <= 20; ++i) { const double kr = c.supportKr * std::pow(2.0, i / 20.0); const double v = prototypeFitness(c, r, kr, f); if (v > best) best = v, bk = kr; }
      std::cout << "[explore band " << hi << "] noise " << noise << " correct " << corr << ": " << 100 * (bk / c.supportKr - 1) << "%\n";
    }
  }
  for (double noise : {0.0, 5.0}) {
    const PrototypeRecord r = simulatePrototypeRecord(c, hydro::franklinSea(), 0.1, 4096, 600, noise, 5);
    const double plain = bestKr(r, 300, false, 2.0, c), pc = bestKr(r, 300, true, 2.0, c);
    std::cout << "[explore] noise " << noise << ": loads ignored " << 100 * (plain / c.supportKr - 1) << "%, predictor-corrector " << 100 * (pc / c.supportKr - 1) << "%\n";
  }
  PrototypeCase h = prototypeSubstructure2();
  for (double noise : {0.0, 5.0, 10.0}) {
    const PrototypeRecord r = simulatePrototypeRecord(h, hydro::franklinSea(), 0.1, 4096, 600, noise, 5);
    std::cout << "[explore horizontal only] noise " << noise << ": loads ignored " << 100 * (bestKr(r, 300, false, 2.0, h) / h.supportKr - 1) << "%\n";
  }
}
