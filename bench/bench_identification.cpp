// Identification inner loop (issues 6 and 11): one fitness evaluation of the 1:210 lower-leg
// substructure in each domain, on a synthetic record made by the complete model.
//   BM_ReducedTransfer200to500     transfer functions on the 2458 lines of 200-500 Hz at 0.122 Hz
//   BM_TimeDomainFitness           eq. 3.5 on 4096 samples (all 4096 lines, two 8192-point FFT passes per output)
//   BM_TimeDomainFitnessNoiseWeighted  the same with the errors-in-variables weight
//   BM_FrequencyDomainFitness      eq. 4.1 on 2458 lines (T S_aa T^H per line)
//   BM_FrequencyDomainFitnessNoiseWeighted  the same with the noise taken off and the weight
#include <benchmark/benchmark.h>

#include <numbers>

#include "core/identification/objectives.h"
#include "core/identification/synthetic_record.h"
#include "core/model/builtin_rigs.h"

using namespace spud;
using namespace spud::ident;

namespace {

struct Setup {
  Session session = builtinSession("lab-1to210");
  std::vector<Location> stations{Location::onLeg(0, 0.143), Location::onLeg(0, 0.286), Location::onLeg(0, 0.428)};
  FrameModel model = buildFrameModel(session.rig, stations);
  StructuralMatrices s = structuralMatrices(model);
  std::vector<OutputSpec> internal{outputForQuantity("acceleration_x", stations[0], "CH6"),
                                   outputForQuantity("acceleration_x", stations[1], "CH5")};
  ReducedSubstructure reduced{model, 0, 0.428, internal};
  SubstructureRecord record = synthesizeRecord(model, s, 0, 0.428, internal, SyntheticRecordOptions{});
  SubstructureParameters p{600.0, 0.5, 2e-6};
};

const Setup& setup() {
  static const Setup s;
  return s;
}

void BM_ReducedTransfer200to500(benchmark::State& state) {
  const Setup& s = setup();
  const double df = 2000.0 / 16384.0;
  const Eigen::Index lines = static_cast<Eigen::Index>(300.0 / df) + 1;
  const Eigen::VectorXd w = Eigen::VectorXd::LinSpaced(lines, 200.0, 200.0 + (lines - 1) * df) * (2 * std::numbers::pi);
  std::vector<Eigen::MatrixXcd> T;
  for (auto _ : state) {
    s.reduced.transfer(s.p, w, T);
    benchmark::DoNotOptimize(T.data());
  }
  state.counters["basis"] = static_cast<double>(s.reduced.basisSize());
  state.counters["lines"] = static_cast<double>(lines);
}
BENCHMARK(BM_ReducedTransfer200to500)->Unit(benchmark::kMicrosecond);

// The per-evaluation part: the 16 x 16 eigenproblem (the rank-one secular equation),
// static shapes and residues.
void BM_PoleResidue(benchmark::State& state) {
  const Setup& s = setup();
  for (auto _ : state) benchmark::DoNotOptimize(s.reduced.poleResidue(s.p).residues.data());
}
BENCHMARK(BM_PoleResidue)->Unit(benchmark::kMicrosecond);

// The per-line part of the pole-residue form on the lines w (rad/s): the lowest modes
// divided exactly, the rest as one power series (counters exact, terms).
void timeTransferOnLines(benchmark::State& state, const Eigen::VectorXd& w) {
  const Setup& s = setup();
  const PoleResidueTransfer t = s.reduced.poleResidue(s.p);
  Eigen::MatrixXd re, im;
  for (auto _ : state) {
    transferOnLines(t, w, re, im);
    benchmark::DoNotOptimize(re.data());
  }
  const TransferSplit split = transferSplit(t, w.maxCoeff());
  state.counters["modes"] = static_cast<double>(t.lambda.size());
  state.counters["exact"] = static_cast<double>(split.exactModes);
  state.counters["terms"] = static_cast<double>(split.seriesTerms);
}

// The same 2458 lines as BM_ReducedTransfer200to500.
void BM_TransferOnLines200to500(benchmark::State& state) {
  const double df = 2000.0 / 16384.0;
  const Eigen::Index lines = static_cast<Eigen::Index>(300.0 / df) + 1;
  timeTransferOnLines(state, Eigen::VectorXd::LinSpaced(lines, 200.0, 200.0 + (lines - 1) * df) * (2 * std::numbers::pi));
}
BENCHMARK(BM_TransferOnLines200to500)->Unit(benchmark::kMicrosecond);

// The time-domain objective's grid: every line of the zero-padded 8192-point record, from
// df to Nyquist (TimeDomainObjective simulates on all of them before it cuts the record).
void BM_TransferOnLinesTimeDomainGrid(benchmark::State& state) {
  const double df = 2000.0 / 8192.0;
  timeTransferOnLines(state, Eigen::VectorXd::LinSpaced(4096, df, 4096 * df) * (2 * std::numbers::pi));
}
BENCHMARK(BM_TransferOnLinesTimeDomainGrid)->Unit(benchmark::kMicrosecond);

void BM_TimeDomainFitness(benchmark::State& state) {
  const Setup& s = setup();
  const TimeDomainObjective obj(s.reduced, s.record, ObjectiveOptions{});
  for (auto _ : state) benchmark::DoNotOptimize(obj.fitness(s.p));
}
BENCHMARK(BM_TimeDomainFitness)->Unit(benchmark::kMicrosecond);

// The benchmark record on an 8-bit grid's floors (steps 1/8 of each channel's RMS), which
// switch the errors-in-variables weight on.
SubstructureRecord recordWithFloors() {
  SubstructureRecord rec = setup().record;
  rec.quantisationStep.resize(5);
  for (Eigen::Index c = 0; c < 5; ++c) {
    const Eigen::RowVectorXd x = c < 3 ? rec.interface.row(c) : rec.internal.row(c - 3);
    rec.quantisationStep[c] = std::sqrt(x.squaredNorm() / static_cast<double>(x.size())) / 8.0;
  }
  return rec;
}

void BM_TimeDomainFitnessNoiseWeighted(benchmark::State& state) {
  // Eq. 3.5 with the weight: one sqrt, one division and ~15 flops more per band line and output.
  const Setup& s = setup();
  const TimeDomainObjective obj(s.reduced, recordWithFloors(), ObjectiveOptions{});
  if (!obj.weighted()) state.SkipWithError("the record's floors did not switch the weighting on");
  for (auto _ : state) benchmark::DoNotOptimize(obj.fitness(s.p));
}
BENCHMARK(BM_TimeDomainFitnessNoiseWeighted)->Unit(benchmark::kMicrosecond);

void BM_FrequencyDomainFitness(benchmark::State& state) {
  const Setup& s = setup();
  const FrequencyDomainObjective obj(s.reduced, s.record, ObjectiveOptions{});
  for (auto _ : state) benchmark::DoNotOptimize(obj.fitness(s.p));
}
BENCHMARK(BM_FrequencyDomainFitness)->Unit(benchmark::kMicrosecond);

void BM_FrequencyDomainFitnessNoiseWeighted(benchmark::State& state) {
  // Eq. 4.1 with the noise taken off and the weight: per line the residual noise of each
  // output (3 multiply-adds per interface channel), then one sqrt and one division per term.
  const Setup& s = setup();
  const FrequencyDomainObjective obj(s.reduced, recordWithFloors(), ObjectiveOptions{});
  if (!obj.weighted()) state.SkipWithError("the record's floors did not switch the weighting on");
  for (auto _ : state) benchmark::DoNotOptimize(obj.fitness(s.p));
}
BENCHMARK(BM_FrequencyDomainFitnessNoiseWeighted)->Unit(benchmark::kMicrosecond);

}  // namespace
