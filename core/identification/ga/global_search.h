#pragma once
// The global search of an identification: the thesis's SSRM over iGAMAS, or one of two
// library optimisers from pagmo2 for comparison (issue 6: "compare iGAMAS/SSRM with at
// least one library optimiser on accuracy versus evaluations"):
//   cmaes  covariance matrix adaptation evolution strategy (pagmo::cmaes);
//   de     differential evolution, rand/1/exp (pagmo::de).
// All three search the same genes in [0, 1] for the same fitness, report progress through
// the same GenerationReport stream, honour a cancel within one generation, and are seeded
// and reproducible. The library optimisers get SSRM's nominal budget: a population of
// 3 x speciesSize (SSRM's three evolving species) for runs x generations generations, i.e.
// runs x generations x 3 x speciesSize evaluations (45,000 at the study's settings; SSRM's
// regenerated species add 3%); they may stop earlier on their own convergence tests.
// pagmo 2.18's CMA-ES and DE evaluate one individual at a time: GaOptions::threads does
// not speed them up.
#include <string>
#include <vector>

#include "core/identification/ga/igamas.h"

namespace spud::ident {

enum class Optimizer { Ssrm, Cmaes, De };

// "ssrm", "cmaes", "de" and back; optimizerFromName throws InputError naming the choices.
Optimizer optimizerFromName(const std::string& name);
const char* optimizerName(Optimizer o);

// The global search of `optimizer` over `limits`: ssrmSearch, or the pagmo algorithm.
// `seedIndividuals` start the search (SSRM: species 1 and half of species 4; the library
// optimisers: members of the initial population).
GaResult globalSearch(Optimizer optimizer, const FitnessFn& f, const Limits& limits, const GaOptions& o,
                      const ProgressFn& progress = {}, const std::vector<Eigen::VectorXd>& seedIndividuals = {});

}  // namespace spud::ident
