// The machine's limits and the identification's scaling (issue 11):
//   BM_PeakFlopsFma             peak double-precision FMA rate of one core (8 independent
//                               accumulator chains, compiled for AVX2+FMA where available)
//   BM_MemoryBandwidthTriad     STREAM triad a = b + s c on 3 x 32 MiB (GB/s counted as 24 B/element)
//   BM_WelchPsd10kx8            Welch cross-spectral matrix of 10k samples x 8 channels (1024 Hann)
//   BM_TimeFitnessVsSamples     eq. 3.5, record length 4096 .. 65536 samples
//   BM_FrequencyFitnessVsElements eq. 4.1, 5 .. 200 elements below the interface
//   BM_PopulationThreads        a generation of 30 individuals of eq. 4.1 on 1 and 2 threads
//   BM_IdentifyOneRecord        one record's identification at the study's settings
//                               (15 runs x 100 generations, ~46k evaluations, Ceres polish)
#include <benchmark/benchmark.h>

#include <thread>

#include "core/dsp/welch.h"
#include "core/identification/identify.h"
#include "core/identification/objectives.h"
#include "core/identification/synthetic_record.h"
#include "core/model/builtin_rigs.h"
#include "core/util/rng.h"

using namespace spud;
using namespace spud::ident;

namespace {

__attribute__((target_clones("arch=x86-64-v3", "default"))) double fmaChains(long n) {
  double a[32];
  for (int i = 0; i < 32; ++i) a[i] = 1.0 + 1e-9 * i;
  const double x = 0.999999999, y = 1e-10;
  for (long k = 0; k < n; ++k)
    for (int i = 0; i < 32; ++i) a[i] = a[i] * x + y;  // 32 independent chains: 8 vectors of 4
  double s = 0.0;
  for (double v : a) s += v;
  return s;
}

void BM_PeakFlopsFma(benchmark::State& state) {
  const long n = 1 << 20;
  for (auto _ : state) benchmark::DoNotOptimize(fmaChains(n));
  state.counters["GFLOP/s"] = benchmark::Counter(2.0 * 32 * n, benchmark::Counter::kIsIterationInvariantRate, benchmark::Counter::kIs1000);
}
BENCHMARK(BM_PeakFlopsFma)->Unit(benchmark::kMillisecond);

void BM_MemoryBandwidthTriad(benchmark::State& state) {
  const std::size_t n = (32u << 20) / sizeof(double);
  std::vector<double> a(n, 0.0), b(n, 1.0), c(n, 2.0);
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + 0.5 * c[i];
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  state.counters["GB/s"] = benchmark::Counter(24.0 * static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate,
                                              benchmark::Counter::kIs1000);
}
BENCHMARK(BM_MemoryBandwidthTriad)->Unit(benchmark::kMillisecond);

void BM_WelchPsd10kx8(benchmark::State& state) {
  Rng rng(5);
  Eigen::MatrixXd x(10000, 8);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = rng.normal();
  dsp::WelchOptions o;
  o.sampleRate = 2000.0;
  o.segment = 1024;
  for (auto _ : state) benchmark::DoNotOptimize(dsp::welchCsd(x, o).S.data());
}
BENCHMARK(BM_WelchPsd10kx8)->Unit(benchmark::kMillisecond);

// The 1:210 lower fore leg below 0.428 m, CH6/CH5 as internal outputs, `elements` below
// the interface (max element length 0.428 / elements).
struct Lab {
  Session session = builtinSession("lab-1to210");
  std::vector<Location> stations{Location::onLeg(0, 0.143), Location::onLeg(0, 0.286), Location::onLeg(0, 0.428)};
  FrameModel model;
  StructuralMatrices s;
  std::vector<OutputSpec> internal{outputForQuantity("acceleration_x", stations[0], "CH6"),
                                   outputForQuantity("acceleration_x", stations[1], "CH5")};
  std::unique_ptr<ReducedSubstructure> reduced;
  explicit Lab(int elements = 0) {
    if (elements > 0) session.rig.maxElementLength = 0.428 / elements + 1e-12;
    model = buildFrameModel(session.rig, stations);
    s = structuralMatrices(model);
    reduced = std::make_unique<ReducedSubstructure>(model, 0, 0.428, internal);
  }
  SubstructureRecord record(Eigen::Index samples) const {
    SyntheticRecordOptions o;
    o.samples = samples;
    o.noisePercent = 5.0;
    return synthesizeRecord(model, s, 0, 0.428, internal, o);
  }
};

const Lab& lab() {
  static const Lab l;
  return l;
}

const SubstructureParameters kP{600.0, 0.5, 2e-6};

void BM_TimeFitnessVsSamples(benchmark::State& state) {
  const Eigen::Index n = state.range(0);
  const SubstructureRecord rec = lab().record(n);
  ObjectiveOptions o;
  o.samples = n;
  const TimeDomainObjective obj(*lab().reduced, rec, o);
  for (auto _ : state) benchmark::DoNotOptimize(obj.fitness(kP));
  state.counters["us_per_1k_samples"] =
      benchmark::Counter(static_cast<double>(n) / 1000.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert,
                         benchmark::Counter::kIs1000);
}
BENCHMARK(BM_TimeFitnessVsSamples)->RangeMultiplier(2)->Range(4096, 65536)->Unit(benchmark::kMicrosecond);

void BM_FrequencyFitnessVsElements(benchmark::State& state) {
  const Lab l(static_cast<int>(state.range(0)));
  const SubstructureRecord rec = l.record(4096);
  const FrequencyDomainObjective obj(*l.reduced, rec, ObjectiveOptions{});
  for (auto _ : state) benchmark::DoNotOptimize(obj.fitness(kP));
  state.counters["dofs"] = static_cast<double>(l.model.dofCount());
}
BENCHMARK(BM_FrequencyFitnessVsElements)->Arg(5)->Arg(10)->Arg(25)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMicrosecond);

void BM_PopulationThreads(benchmark::State& state) {
  const SubstructureRecord rec = lab().record(4096);
  const FrequencyDomainObjective obj(*lab().reduced, rec, ObjectiveOptions{});
  const int threads = static_cast<int>(state.range(0)), population = 30;
  std::vector<SubstructureParameters> pop;
  for (int i = 0; i < population; ++i) pop.push_back({300.0 + 25.0 * i, 0.5, 2e-6});
  std::vector<double> fit(population);
  for (auto _ : state) {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        for (int i = t; i < population; i += threads) fit[static_cast<size_t>(i)] = obj.fitness(pop[static_cast<size_t>(i)]);
      });
    for (auto& th : pool) th.join();
    benchmark::DoNotOptimize(fit.data());
  }
}
BENCHMARK(BM_PopulationThreads)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_IdentifyOneRecord(benchmark::State& state) {
  const SubstructureRecord rec = lab().record(4096);
  IdentifyOptions o;
  o.domain = state.range(0) == 0 ? Domain::Time : Domain::Frequency;
  o.ga.threads = 2;
  const std::vector<Unknown> unknowns{{"support_kr", 275.0, 1100.0}, {"alpha", 0.0, 20.0}, {"beta", 0.0, 2e-5}};
  long evaluations = 0;
  for (auto _ : state) evaluations = identifyRecord(*lab().reduced, rec, kP, unknowns, o, {}).evaluations;
  state.counters["evaluations"] = static_cast<double>(evaluations);
  state.SetLabel(state.range(0) == 0 ? "time domain, 2 threads" : "frequency domain, 2 threads");
}
BENCHMARK(BM_IdentifyOneRecord)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
