// Excitation: generating and writing the lab's ten drive files (2048 samples + 4096 zeros
// at 2 kS/s, PCM24, crest limit 3, sidecars), and the generation alone.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "acquisition/excitation/excitation_generator.h"
#include "acquisition/excitation/excitation_set.h"

namespace {

spud::acq::ExcitationOptions labOptions() {
  spud::acq::ExcitationOptions o;
  o.band = spud::acq::Band{0.0, 1000.0};
  o.sampleRateHz = 2000.0;
  o.samples = 2048;
  o.tailSamples = 4096;
  o.count = 10;
  o.format = spud::acq::SampleFormat::Pcm24;
  return o;
}

void BM_ExciteTenFiles(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / ("spudlab-bench-excite-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto o = labOptions();
  for (auto _ : state) {
    auto files = spud::acq::writeExcitationSet(o, dir, "force", true);
    benchmark::DoNotOptimize(files);
  }
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_ExciteTenFiles)->Unit(benchmark::kMillisecond);

void BM_GenerateTenSignals(benchmark::State& state) {
  const auto o = labOptions();
  for (auto _ : state)
    for (std::uint64_t s = 1; s <= 10; ++s) {
      auto ex = spud::acq::generateExcitation(o, s);
      benchmark::DoNotOptimize(ex.samples.data());
    }
}
BENCHMARK(BM_GenerateTenSignals)->Unit(benchmark::kMillisecond);

}  // namespace
