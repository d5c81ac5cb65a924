#include "core/identification/ga/igamas.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <thread>

#include "core/util/error.h"
#include "core/util/rng.h"

namespace spud::ident {
namespace {

struct Individual {
  Eigen::VectorXd x;
  double fit = 0.0;
};
using Species = std::vector<Individual>;

bool byFitnessDesc(const Individual& a, const Individual& b) { return a.fit > b.fit; }

// Evaluates fitness of every individual whose fit is NaN (not yet evaluated), in parallel.
long evaluate(std::vector<Individual*>& pending, const FitnessFn& f, int threads) {
  auto one = [&](size_t i) {
    try {
      const double v = f(pending[i]->x);
      pending[i]->fit = std::isfinite(v) ? v : 0.0;
    } catch (const NumericalError&) {
      pending[i]->fit = 0.0;  // a non-physical individual is simply unfit
    }
  };
  const size_t n = pending.size();
  const int t = std::max(1, std::min<int>(threads, static_cast<int>(n)));
  if (t == 1) {
    for (size_t i = 0; i < n; ++i) one(i);
  } else {
    // Contiguous blocks per thread; results land in the individuals, so the order of
    // completion does not matter and the run stays deterministic.
    std::vector<std::thread> pool;
    for (int k = 0; k < t; ++k)
      pool.emplace_back([&, k] {
        for (size_t i = n * k / t; i < n * (k + 1) / t; ++i) one(i);
      });
    for (auto& th : pool) th.join();
  }
  pending.clear();
  return static_cast<long>(n);
}

Eigen::VectorXd randomPoint(Rng& rng, const Limits& L) {
  Eigen::VectorXd x(L.lo.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = rng.uniform(L.lo[i], L.hi[i]);
  return x;
}

// Index drawn with the given probabilities (they sum to one).
int draw(Rng& rng, const Eigen::VectorXd& p) {
  double u = rng.uniform(), acc = 0.0;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    acc += p[i];
    if (u < acc) return static_cast<int>(i);
  }
  return static_cast<int>(p.size() - 1);
}

// Non-uniform mutation (Michalewicz): a step towards a random limit that shrinks as
// `progress` goes from 0 to 1; `scale` < 1 makes it local.
double nonUniform(Rng& rng, double x, double lo, double hi, double progress, double scale) {
  const double r = rng.uniform(), shrink = 1.0 - std::pow(r, std::pow(1.0 - std::min(progress, 0.999), 2.0));
  const double up = rng.uniform() < 0.5;
  const double span = (up ? hi - x : x - lo) * scale;
  return std::clamp(x + (up ? 1.0 : -1.0) * span * shrink, lo, hi);
}

enum class Kind { Random, Cyclic, Local };

}  // namespace

std::string GaOptions::validate() const {
  if (runs < 1) return "runs must be at least 1";
  if (generations < 1) return "generations must be at least 1";
  if (speciesSize < 2) return "each species needs at least 2 individuals";
  if (reintroduction < 1) return "the reintroduction interval must be at least 1 generation";
  if (migration < 0 || migration > 1 || crossover < 0 || crossover > 1 || mutation < 0 || mutation > 1)
    return "migration, crossover and mutation rates must lie in [0, 1]";
  if (!(window > 0)) return "the SSRM window must be positive";
  if (threads < 1) return "threads must be at least 1";
  return "";
}

Eigen::VectorXd selectionProbabilities(int n) {
  Eigen::VectorXd p(n);
  const double d = static_cast<double>(n) * n + n;
  for (int r = 1; r <= n; ++r) p[r - 1] = 2.0 * r / d;
  return p;
}

Eigen::VectorXd survivalProbabilities(int n) {
  Eigen::VectorXd p(n);
  const double d = static_cast<double>(n) * n + n;
  for (int r = 1; r <= n; ++r) p[r - 1] = 1.0 - (d - 2.0 * r) / d;
  return p;
}

Limits ssrmLimits(const std::vector<Eigen::VectorXd>& bests, const Limits& original, double window) {
  const Eigen::Index d = original.lo.size();
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(d), var = Eigen::VectorXd::Zero(d);
  for (const auto& b : bests) mean += b;
  mean /= static_cast<double>(bests.size());
  for (const auto& b : bests) var += (b - mean).cwiseAbs2();
  var /= std::max<double>(1.0, static_cast<double>(bests.size()) - 1.0);
  Limits L{original.lo, original.hi};
  for (Eigen::Index i = 0; i < d; ++i) {
    // Never narrower than 1e-4 of the original range, so the search keeps moving.
    const double half = std::max(window * std::sqrt(var[i]), 0.5e-4 * (original.hi[i] - original.lo[i]));
    L.lo[i] = std::max(original.lo[i], mean[i] - half);
    L.hi[i] = std::min(original.hi[i], mean[i] + half);
  }
  return L;
}

GaResult igamasRun(const FitnessFn& f, const Limits& L, const GaOptions& o, std::uint64_t runSeed, int runIndex,
                   const std::vector<Eigen::VectorXd>& seeds, const ProgressFn& progress, long evalsSoFar) {
  Rng rng(runSeed);
  const int n = o.speciesSize;
  const Eigen::Index d = L.lo.size();
  long evals = 0;
  std::vector<Individual*> pending;
  Species sp[3];  // species 2, 3, 4
  for (int s = 0; s < 3; ++s) {
    sp[s].resize(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      sp[s][i].x = randomPoint(rng, L);
      if (s == 2 && !seeds.empty() && i < n / 2)
        sp[s][i].x = seeds[static_cast<size_t>(i) % seeds.size()].cwiseMax(L.lo).cwiseMin(L.hi);
      pending.push_back(&sp[s][i]);
    }
  }
  Species elite;  // species 1
  for (const auto& sx : seeds) elite.push_back({sx.cwiseMax(L.lo).cwiseMin(L.hi), 0.0});
  for (auto& e : elite) pending.push_back(&e);
  evals += evaluate(pending, f, o.threads);

  const Eigen::VectorXd pSel = selectionProbabilities(n), pSurv = survivalProbabilities(n);
  auto updateElite = [&] {
    for (int s = 0; s < 3; ++s) elite.insert(elite.end(), sp[s].begin(), sp[s].end());
    std::stable_sort(elite.begin(), elite.end(), byFitnessDesc);
    if (elite.size() > static_cast<size_t>(n)) elite.resize(static_cast<size_t>(n));
  };
  updateElite();
  GaResult res;
  for (int g = 0; g < o.generations; ++g) {
    Species offspring[3];
    for (int s = 0; s < 3; ++s) {
      std::stable_sort(sp[s].begin(), sp[s].end(), [](const Individual& a, const Individual& b) { return a.fit < b.fit; });
      const Kind kind = s == 0 ? Kind::Random : s == 1 ? Kind::Cyclic : Kind::Local;
      offspring[s].resize(static_cast<size_t>(n));
      for (int i = 0; i < n; i += 2) {
        Eigen::VectorXd a = sp[s][draw(rng, pSel)].x, b = sp[s][draw(rng, pSel)].x;
        if (rng.uniform() < o.crossover) {
          if (d == 1) {  // one gene: arithmetic blend
            const double lam = rng.uniform();
            const Eigen::VectorXd a0 = a;
            a = lam * a0 + (1 - lam) * b;
            b = lam * b + (1 - lam) * a0;
          } else if (kind == Kind::Cyclic) {  // multipoint: every gene swapped with probability 1/2
            for (Eigen::Index k = 0; k < d; ++k)
              if (rng.uniform() < 0.5) std::swap(a[k], b[k]);
          } else {  // simple: one cut point
            const Eigen::Index cut = 1 + static_cast<Eigen::Index>(rng.uniform() * static_cast<double>(d - 1));
            for (Eigen::Index k = cut; k < d; ++k) std::swap(a[k], b[k]);
          }
        }
        for (Eigen::VectorXd* c : {&a, &b})
          for (Eigen::Index k = 0; k < d; ++k) {
            if (rng.uniform() >= o.mutation) continue;
            const double lo = L.lo[k], hi = L.hi[k];
            switch (kind) {
              case Kind::Random: (*c)[k] = rng.uniform(lo, hi); break;
              case Kind::Cyclic: (*c)[k] = nonUniform(rng, (*c)[k], lo, hi, double(g % o.reintroduction) / o.reintroduction, 1.0); break;
              case Kind::Local: (*c)[k] = nonUniform(rng, (*c)[k], lo, hi, double(g) / o.generations, 0.1); break;
            }
          }
        offspring[s][i].x = a;
        if (i + 1 < n) offspring[s][i + 1].x = b;
      }
      for (auto& c : offspring[s]) pending.push_back(&c);
    }
    evals += evaluate(pending, f, o.threads);
    for (int s = 0; s < 3; ++s) {
      // Survival (eq. 1.2): half the places go to old individuals drawn by rank without
      // replacement with P_survival (sp[s] is sorted worst first: rank = index + 1), the
      // best always among them; offspring fill the other places, best first.
      Species next{sp[s].back()};
      std::vector<bool> taken(static_cast<size_t>(n), false);
      taken.back() = true;
      while (next.size() < static_cast<size_t>(n / 2)) {
        const int i = draw(rng, pSurv);
        if (taken[static_cast<size_t>(i)]) continue;
        taken[static_cast<size_t>(i)] = true;
        next.push_back(sp[s][i]);
      }
      std::stable_sort(offspring[s].begin(), offspring[s].end(), byFitnessDesc);
      for (const auto& c : offspring[s]) {
        if (next.size() >= static_cast<size_t>(n)) break;
        next.push_back(c);
      }
      sp[s] = std::move(next);
    }
    updateElite();
    // Migration between neighbouring species (2-3, 3-4).
    for (int s = 0; s < 2; ++s)
      for (int i = 0; i < n; ++i)
        if (rng.uniform() < o.migration) std::swap(sp[s][i], sp[s + 1][static_cast<size_t>(rng.uniform() * n) % n]);
    if ((g + 1) % o.reintroduction == 0 && g + 1 < o.generations) {
      for (int s = 0; s < 2; ++s)
        for (auto& ind : sp[s]) {
          ind.x = randomPoint(rng, L);
          pending.push_back(&ind);
        }
      evals += evaluate(pending, f, o.threads);
      for (int i = 0; i < n; ++i) sp[2][i] = elite[static_cast<size_t>(i) % elite.size()];
    }
    if (progress) {
      GenerationReport rep;
      rep.run = runIndex;
      rep.generation = g + 1;
      rep.bestFitness = elite.front().fit;
      double sum = 0.0;
      for (int s = 0; s < 3; ++s)
        for (const auto& ind : sp[s]) sum += ind.fit;
      rep.meanFitness = sum / (3.0 * n);
      rep.best = elite.front().x;
      rep.limits = L;
      rep.evaluations = evalsSoFar + evals;
      if (!progress(rep)) {
        res.cancelled = true;
        break;
      }
    }
  }
  res.best = elite.front().x;
  res.bestFitness = elite.front().fit;
  res.evaluations = evals;
  res.finalLimits = L;
  return res;
}

void validateSearch(const Limits& limits, const GaOptions& o) {
  if (const std::string e = o.validate(); !e.empty()) throw InputError("GA options", e);
  for (Eigen::Index i = 0; i < limits.lo.size(); ++i)
    if (!(limits.lo[i] < limits.hi[i])) throw InputError("search bounds", "min must be below max for every unknown");
}

GaResult ssrmSearch(const FitnessFn& f, const Limits& original, const GaOptions& o, const ProgressFn& progress,
                    const std::vector<Eigen::VectorXd>& seeds) {
  validateSearch(original, o);
  GaResult total;
  total.bestFitness = -1.0;
  Limits L = original;
  for (int run = 0; run < o.runs; ++run) {
    const GaResult r = igamasRun(f, L, o, o.seed * 1000003ULL + static_cast<std::uint64_t>(run) * 7919ULL, run + 1, seeds,
                                 progress, total.evaluations);
    total.evaluations += r.evaluations;
    total.runBests.push_back(r.best);
    if (r.bestFitness > total.bestFitness) {
      total.bestFitness = r.bestFitness;
      total.best = r.best;
    }
    if (r.cancelled) {
      total.cancelled = true;
      break;
    }
    if (static_cast<int>(total.runBests.size()) >= o.ssrmStartRun) L = ssrmLimits(total.runBests, original, o.window);
  }
  total.finalLimits = L;
  return total;
}

}  // namespace spud::ident
