// Oscilloscope CSV import throughput: a plain 8-channel CSV (time + 8 columns, the
// lab scope's channel count) written to a temp folder, then imported. Counters:
// rows/s, MB/s and the process's peak RSS after the import.
// Default: 1 million rows (about 120 MB, well under 30 s with generation) and a
// 10k-row file (the lab's record length). SPUDLAB_BENCH_SCOPE_ROWS=10000000 runs the
// 10-million-row case of the issue.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "acquisition/scope/scope_import.h"

namespace {
namespace fs = std::filesystem;

fs::path makeFile(long rows) {
  const fs::path p = fs::temp_directory_path() / ("spudlab-bench-scope-" + std::to_string(rows) + ".csv");
  if (fs::exists(p)) return p;
  std::FILE* f = std::fopen(p.string().c_str(), "wb");
  if (!f) return p;
  std::fputs("time,CH1,CH2,CH3,CH4,CH5,CH6,CH7,CH8\n", f);
  char line[256];
  for (long i = 0; i < rows; ++i) {
    const double t = i * 5e-4;
    int n = std::snprintf(line, sizeof line, "%.9e", t);
    for (int k = 0; k < 8; ++k) n += std::snprintf(line + n, sizeof line - n, ",%.6e", std::sin(0.001 * i * (k + 1)) * (k + 1));
    line[n++] = '\n';
    std::fwrite(line, 1, static_cast<std::size_t>(n), f);
  }
  std::fclose(f);
  return p;
}

void importRows(benchmark::State& state, long rows) {
  const fs::path p = makeFile(rows);
  const double mb = static_cast<double>(fs::file_size(p)) / 1e6;
  std::size_t samples = 0;
  for (auto _ : state) {
    const spud::acq::ScopeRecord r = spud::acq::importScopeCsv(p);
    samples = r.samples();
    benchmark::DoNotOptimize(r.channels.back().values.data());
  }
  if (samples != static_cast<std::size_t>(rows)) state.SkipWithError("short import");
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  state.counters["rows/s"] = benchmark::Counter(static_cast<double>(rows), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["MB/s"] = benchmark::Counter(mb, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["file_MB"] = mb;
  state.counters["samples_MB"] = static_cast<double>(rows) * 9 * 8 / 1e6;
  state.counters["peak_RSS_MB"] = static_cast<double>(u.ru_maxrss) / 1024.0;
}

long bigRows() {
  const char* e = std::getenv("SPUDLAB_BENCH_SCOPE_ROWS");
  return e ? std::atol(e) : 1000000L;
}

void BM_ScopeImport10kRows(benchmark::State& s) { importRows(s, 10000); }
void BM_ScopeImportLarge(benchmark::State& s) { importRows(s, bigRows()); }

}  // namespace

BENCHMARK(BM_ScopeImport10kRows)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ScopeImportLarge)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
