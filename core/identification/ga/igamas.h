#pragma once
// Genetic search of the thesis (chapter 1, after Koh & Perry 2010): iGAMAS, an improved
// genetic algorithm with migration and artificial selection, run repeatedly by SSRM, the
// search space reduction method.
//
// iGAMAS keeps four species evolving together:
//   1  stores the best individuals found so far (no evaluations of its own);
//   2  random mutation; regenerated at random every `reintroduction` generations;
//   3  cyclic non-uniform mutation; regenerated with species 2;
//   4  local non-uniform mutation; reintroduced from species 1 at the same interval.
// Parents are drawn by ranking, P_selection(R) = 2R / (n^2 + n) (eq. 1.1, rank R = n the
// best); survivors are drawn with P_survival(R) = 1 - (n^2 + n - 2R) / (n^2 + n) (eq. 1.2,
// which equals 2R / (n^2 + n): half of each species survives, the best always, offspring
// take the rest); simple and multipoint crossover; migration between species 2-3 and 3-4.
// SSRM (eq. 1.3): after `ssrmStartRun` runs, each parameter's limits become the mean +-
// window x standard deviation of the runs' best results, never beyond the original limits.
// Genes are floating point. Every random draw comes from one seeded spud::Rng in the
// calling thread, so a run reproduces exactly whatever the thread count.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace spud::ident {

struct Limits {
  Eigen::VectorXd lo, hi;
};

struct GaOptions {
  int runs = 15;             // SSRM runs of iGAMAS
  int generations = 100;     // per run
  int speciesSize = 10;      // individuals in each of species 2, 3, 4 (population 30)
  int reintroduction = 30;   // generations between regenerating species 2, 3 and reintroducing 4
  double migration = 0.05;   // probability per individual of migrating to the neighbour species
  double crossover = 0.8;
  double mutation = 0.2;     // per gene
  double window = 4.0;       // SSRM: limits = mean +- window * std
  int ssrmStartRun = 3;      // SSRM narrows the limits once this many runs are done
  std::uint64_t seed = 1;
  int threads = 1;           // fitness evaluations in parallel (capped at the cores)
  // Returns an error message, or "" when the options are usable.
  std::string validate() const;
};

// Fitness to maximise; called concurrently from `threads` threads, so it must be
// thread-safe. Throwing spud::NumericalError marks an individual as unfit (fitness 0).
using FitnessFn = std::function<double(const Eigen::VectorXd&)>;

struct GenerationReport {
  int run = 0, generation = 0;
  double bestFitness = 0.0, meanFitness = 0.0;
  Eigen::VectorXd best;
  Limits limits;
  long evaluations = 0;
};
// Called after each generation; return false to cancel (the search stops within one generation).
using ProgressFn = std::function<bool(const GenerationReport&)>;

struct GaResult {
  Eigen::VectorXd best;
  double bestFitness = 0.0;
  long evaluations = 0;
  std::vector<Eigen::VectorXd> runBests;
  Limits finalLimits;
  bool cancelled = false;
};

// One iGAMAS run inside `limits`. `seedIndividuals` (may be empty) start species 1 and
// half of species 4 (the thesis's damage-detection start from an earlier identification).
GaResult igamasRun(const FitnessFn& f, const Limits& limits, const GaOptions& o, std::uint64_t runSeed, int runIndex,
                   const std::vector<Eigen::VectorXd>& seedIndividuals, const ProgressFn& progress, long evaluationsSoFar);

// Throws InputError when the options are unusable or a limit's min is not below its max:
// what every global search (ssrmSearch, ga/global_search.h) checks before it starts.
void validateSearch(const Limits& limits, const GaOptions& o);

// SSRM over iGAMAS: o.runs runs, narrowing the limits after o.ssrmStartRun runs.
GaResult ssrmSearch(const FitnessFn& f, const Limits& original, const GaOptions& o, const ProgressFn& progress = {},
                    const std::vector<Eigen::VectorXd>& seedIndividuals = {});

// Ranking probabilities over ranks 1..n (eq. 1.1) and survival probabilities (eq. 1.2).
Eigen::VectorXd selectionProbabilities(int n);
Eigen::VectorXd survivalProbabilities(int n);

// SSRM's narrowed limits from the runs' bests (eq. 1.3), clipped to `original`.
Limits ssrmLimits(const std::vector<Eigen::VectorXd>& runBests, const Limits& original, double window);

}  // namespace spud::ident
