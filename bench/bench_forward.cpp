// Inner loop of identification (issue 2 speed section): substructure forward analyses of
// the 1:210 lower leg (0.02 m elements) below the 0.428 m interface.
//   BM_SubstructureNewmark   time domain, 4096 samples at 0.5 ms (eq. 2.15, dense Newmark)
//   BM_SubstructureFrequency frequency domain, 200-500 Hz at 0.122 Hz (2458 lines, eq. 2.31)
// Flop counts as implemented are reported as counters (see bench/README.md).
#include <benchmark/benchmark.h>

#include <numbers>

#include "core/analysis/frequency_response.h"
#include "core/analysis/newmark.h"
#include "core/analysis/substructure.h"
#include "core/dsp/random_signal.h"
#include "core/model/builtin_rigs.h"

using namespace spud;

namespace {

struct LowerLeg {
  Session session = builtinSession("lab-1to210");
  std::vector<Location> stations;
  FrameModel model;
  StructuralMatrices s;
  Substructure sub;
  std::vector<OutputSpec> outs;
  LowerLeg()
      : stations{Location::onLeg(0, 0.143), Location::onLeg(0, 0.286), Location::onLeg(0, 0.428)},
        model(buildFrameModel(session.rig, stations)),
        s(structuralMatrices(model)),
        sub(Substructure::onLeg(model, s, 0, 0.0, 0.428)) {
    outs = {outputForQuantity("acceleration_x", Location::onLeg(0, 0.143), "CH6"),
            outputForQuantity("acceleration_x", Location::onLeg(0, 0.286), "CH5")};
  }
};

const LowerLeg& leg() {
  static const LowerLeg l;
  return l;
}

void BM_SubstructureNewmark(benchmark::State& state) {
  const LowerLeg& l = leg();
  const Eigen::Index n = 4096;
  Eigen::MatrixXd aj(l.sub.nj(), n);
  for (Eigen::Index i = 0; i < aj.rows(); ++i) aj.row(i) = dsp::bandLimitedNoise(n, 2000.0, 0.0, 1000.0, 10 + i).transpose();
  for (auto _ : state) {
    SubstructureRun run = runSubstructure(l.sub, aj, 0.0005);
    benchmark::DoNotOptimize(run.internal.a.data());
  }
  const double nr = static_cast<double>(l.sub.nr());
  // Per step: three dense n_r x n_r products (M, C on the Newmark history; the LLT
  // solve's two triangular sweeps) ~ 4 n_r^2 multiply-adds, plus the coupling terms.
  state.counters["n_r"] = nr;
  state.counters["flops_per_run"] = 2.0 * (4 * nr * nr + 3 * nr * l.sub.nj()) * n;
}
BENCHMARK(BM_SubstructureNewmark)->Unit(benchmark::kMicrosecond);

void BM_SubstructureFrequency(benchmark::State& state) {
  const LowerLeg& l = leg();
  const double df = 2000.0 / 16384.0;
  const int lines = static_cast<int>((500.0 - 200.0) / df) + 1;
  for (auto _ : state) {
    for (int k = 0; k < lines; ++k) {
      const double w = 2 * std::numbers::pi * (200.0 + k * df);
      Eigen::MatrixXcd T = substructureTransfer(l.model, l.sub, l.outs, w);
      benchmark::DoNotOptimize(T.data());
    }
  }
  const double nr = static_cast<double>(l.sub.nr());
  state.counters["lines"] = lines;
  state.counters["flops_per_run"] = lines * 8.0 * (2.0 / 3.0 * nr * nr * nr);  // complex LU per line
}
BENCHMARK(BM_SubstructureFrequency)->Unit(benchmark::kMicrosecond);

}  // namespace

#include "core/analysis/modal_substructure.h"

namespace {

void BM_SubstructureModalNewmark(benchmark::State& state) {
  const LowerLeg& l = leg();
  const Eigen::Index n = 4096;
  Eigen::MatrixXd aj(l.sub.nj(), n);
  for (Eigen::Index i = 0; i < aj.rows(); ++i) aj.row(i) = dsp::bandLimitedNoise(n, 2000.0, 0.0, 1000.0, 10 + i).transpose();
  const ModalSubstructure fast(l.model, l.sub, l.outs, l.session.rig.damping.alpha, l.session.rig.damping.beta);
  for (auto _ : state) {
    Eigen::MatrixXd y = fast.run(aj, 0.0005);
    benchmark::DoNotOptimize(y.data());
  }
  const double nm = static_cast<double>(fast.modeCount()), nj = static_cast<double>(l.sub.nj());
  // Modal forces 3 x (modes x n_j) MACs, ~14 flops of recursion per mode, outputs.
  state.counters["modes"] = nm;
  state.counters["flops_per_run"] = (2.0 * 3 * nm * nj + 14.0 * nm + 2.0 * l.outs.size() * (nm + nj)) * n;
}
BENCHMARK(BM_SubstructureModalNewmark)->Unit(benchmark::kMicrosecond);

}  // namespace

#include "core/analysis/modal.h"

namespace {

// The complete 1:210 model's modes, as the static/impact fits of calibration and
// diagnosis solve them at every evaluation: all modes with their shapes, against the
// frequencies alone (naturalFrequencies, the same eigenvalues without the vectors).
void BM_ModalAnalysisCompleteModel(benchmark::State& state) {
  const LowerLeg& l = leg();
  for (auto _ : state) {
    ModalResult r = modalAnalysis(l.model);
    benchmark::DoNotOptimize(r.omega.data());
  }
  state.counters["dofs"] = static_cast<double>(l.model.dofCount());
}
BENCHMARK(BM_ModalAnalysisCompleteModel)->Unit(benchmark::kMillisecond);

void BM_NaturalFrequenciesCompleteModel(benchmark::State& state) {
  const LowerLeg& l = leg();
  for (auto _ : state) {
    Eigen::VectorXd w = naturalFrequencies(l.model);
    benchmark::DoNotOptimize(w.data());
  }
  state.counters["dofs"] = static_cast<double>(l.model.dofCount());
}
BENCHMARK(BM_NaturalFrequenciesCompleteModel)->Unit(benchmark::kMillisecond);

// The same eigenvalues with the shapes of four modes (the diagnosis's impact stage follows
// the modes near its peaks by shape): each by inverse iteration on the tridiagonal form.
void BM_SelectedModesCompleteModel(benchmark::State& state) {
  const LowerLeg& l = leg();
  for (auto _ : state) {
    SelectedModes r = selectedModes(l.model, [](const Eigen::VectorXd&) { return std::vector<Eigen::Index>{0, 1, 2, 3}; });
    benchmark::DoNotOptimize(r.phi.data());
  }
  state.counters["dofs"] = static_cast<double>(l.model.dofCount());
}
BENCHMARK(BM_SelectedModesCompleteModel)->Unit(benchmark::kMillisecond);

}  // namespace
