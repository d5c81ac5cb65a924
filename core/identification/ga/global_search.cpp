#include "core/identification/ga/global_search.h"

#include <cmath>
#include <memory>
#include <utility>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "core/util/error.h"

namespace spud::ident {
namespace {

// The cost pagmo minimises for an individual that cannot be evaluated (the GA's fitness 0).
constexpr double kUnfitCost = 1e300;

struct CancelSearch {};  // thrown out of pagmo's evolve when the progress callback says stop

// What every copy of the pagmo problem shares (pagmo copies the user's problem into each
// population): the fitness, the best so far and the generation being filled. pagmo 2.18's
// CMA-ES and DE call the fitness from one thread, so nothing here is locked.
struct SearchState {
  const FitnessFn* fitness = nullptr;
  const ProgressFn* progress = nullptr;
  Limits limits;
  long populationSize = 1;
  GaResult result;
  double generationSum = 0.0;
};

// The identification as a pagmo problem: minimise 1 / fitness over the genes in `limits`.
struct FitnessProblem {
  std::shared_ptr<SearchState> state;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    SearchState& s = *state;
    const Eigen::VectorXd genes = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
    double fit = 0.0;
    try {
      fit = (*s.fitness)(genes);
    } catch (const NumericalError&) {
      fit = 0.0;  // as in iGAMAS: a parameter set the model refuses is unfit
    }
    if (!std::isfinite(fit) || !(fit > 0.0)) fit = 0.0;
    GaResult& r = s.result;
    ++r.evaluations;
    if (fit > r.bestFitness) r.bestFitness = fit, r.best = genes;
    s.generationSum += fit;
    // A generation ends with each population's worth of evaluations, the initial population
    // first; one report after each later one, so a generation here is what a generation of
    // the GA is in the progress stream.
    const long p = s.populationSize;
    const bool generationEnds = r.evaluations >= p && (r.evaluations - p) % p == 0;
    if (generationEnds && r.evaluations > p && *s.progress) {
      GenerationReport rep;
      rep.run = 1;
      rep.generation = static_cast<int>((r.evaluations - p) / p);
      rep.bestFitness = r.bestFitness;
      rep.meanFitness = s.generationSum / static_cast<double>(p);
      rep.best = r.best;
      rep.limits = s.limits;
      rep.evaluations = r.evaluations;
      if (!(*s.progress)(rep)) {
        r.cancelled = true;
        throw CancelSearch{};
      }
    }
    if (generationEnds) s.generationSum = 0.0;
    return {fit > 0.0 ? 1.0 / fit : kUnfitCost};
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    const Limits& l = state->limits;
    return {pagmo::vector_double(l.lo.data(), l.lo.data() + l.lo.size()), pagmo::vector_double(l.hi.data(), l.hi.data() + l.hi.size())};
  }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }
};

GaResult librarySearch(Optimizer which, const FitnessFn& f, const Limits& limits, const GaOptions& o, const ProgressFn& progress,
                       const std::vector<Eigen::VectorXd>& seeds) {
  validateSearch(limits, o);
  auto state = std::make_shared<SearchState>();
  state->fitness = &f;
  state->progress = &progress;
  state->limits = limits;
  state->populationSize = 3L * o.speciesSize;
  state->result.bestFitness = -1.0;
  state->result.finalLimits = limits;
  // Same budget as SSRM's nominal one: the initial population plus `generations` populations.
  const auto generations = static_cast<unsigned>(static_cast<long>(o.runs) * o.generations - 1);
  // pagmo's seeds are 32-bit; the population and the algorithm draw from different ones.
  const auto seed = static_cast<unsigned>((o.seed * 0x9E3779B97F4A7C15ULL) >> 32);
  pagmo::algorithm algo = which == Optimizer::Cmaes
                              // sigma0 0.3 of the gene range, as CMA-ES's authors advise; ftol and
                              // xtol pagmo's defaults (absolute, on 1/fitness and on the genes).
                              ? pagmo::algorithm(pagmo::cmaes(generations, -1, -1, -1, -1, 0.3, 1e-6, 1e-6, false, true, seed + 1))
                              : pagmo::algorithm(pagmo::de(generations, 0.8, 0.9, 2u, 1e-6, 1e-6, seed + 1));
  try {
    const pagmo::problem prob{FitnessProblem{state}};
    const auto p = static_cast<pagmo::population::size_type>(state->populationSize);
    const auto seeded = std::min<pagmo::population::size_type>(seeds.size(), p);
    pagmo::population pop(prob, p - seeded, seed);
    for (size_t i = 0; i < seeded; ++i) {
      const Eigen::VectorXd g = seeds[i].cwiseMax(limits.lo).cwiseMin(limits.hi);
      pop.push_back(pagmo::vector_double(g.data(), g.data() + g.size()));
    }
    algo.evolve(pop);
  } catch (const CancelSearch&) {
    // state->result holds the best found before the cancel
  }
  GaResult r = state->result;
  r.runBests = {r.best};
  return r;
}

}  // namespace

Optimizer optimizerFromName(const std::string& name) {
  if (name == "ssrm") return Optimizer::Ssrm;
  if (name == "cmaes") return Optimizer::Cmaes;
  if (name == "de") return Optimizer::De;
  throw InputError("optimizer", "'" + name + "' is not one of ssrm (SSRM over iGAMAS), cmaes (pagmo CMA-ES), de (pagmo DE)");
}

const char* optimizerName(Optimizer o) {
  switch (o) {
    case Optimizer::Ssrm: return "ssrm";
    case Optimizer::Cmaes: return "cmaes";
    case Optimizer::De: return "de";
  }
  return "?";
}

GaResult globalSearch(Optimizer optimizer, const FitnessFn& f, const Limits& limits, const GaOptions& o, const ProgressFn& progress,
                      const std::vector<Eigen::VectorXd>& seeds) {
  if (optimizer == Optimizer::Ssrm) return ssrmSearch(f, limits, o, progress, seeds);
  return librarySearch(optimizer, f, limits, o, progress, seeds);
}

}  // namespace spud::ident
