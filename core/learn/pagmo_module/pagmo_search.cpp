// The pagmo2 searches of the tuned fixed-level baseline (CMA-ES or the simple genetic
// algorithm), built as a module that only a tuning loads (core/learn/pagmo_search.hpp).
// docs/LEARNING.md, "Tuned baseline".
#include "core/learn/pagmo_search.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <random>

namespace sfgm {
namespace {

// What every copy of the pagmo problem shares (pagmo copies problems freely): the scored
// candidates, so a level set met again costs nothing, and the best so far.
struct SearchState {
  const PagmoSearchRequest* request = nullptr;
  std::map<ParameterLevels, double> scored;  // levels -> score
  PagmoSearchResult best;
  int evaluations = 0;  // fitness calls, duplicates included: the budget
};

// CMA-ES searches the unit cube (level = 1 + round(24 x)), so its step size means the same
// in every dimension; the GA works on the integer levels directly.
struct LevelProblem {
  std::shared_ptr<SearchState> state;
  bool unit_cube = true;

  ParameterLevels levels_of(const pagmo::vector_double& x) const {
    ParameterLevels l{};
    for (std::size_t k = 0; k < l.size(); ++k) {
      const double level = unit_cube ? 1.0 + std::round(std::clamp(x[k], 0.0, 1.0) * (kLevelCount - 1))
                                     : std::round(std::clamp(x[k], 1.0, static_cast<double>(kLevelCount)));
      l[k] = static_cast<int>(level);
    }
    return l;
  }
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    SearchState& s = *state;
    ++s.evaluations;
    const ParameterLevels levels = levels_of(x);
    auto it = s.scored.find(levels);
    if (it == s.scored.end()) {
      double success = 0.0;
      const double score = s.request->score(levels, &success);
      it = s.scored.emplace(levels, score).first;
      if (s.scored.size() == 1 || score > s.best.score) {
        s.best.levels = levels;
        s.best.score = score;
        s.best.success_percent = success;
      }
    }
    return {-it->second};  // pagmo minimises
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return unit_cube
               ? std::make_pair(pagmo::vector_double(kParameterCount, 0.0), pagmo::vector_double(kParameterCount, 1.0))
               : std::make_pair(pagmo::vector_double(kParameterCount, 1.0),
                                pagmo::vector_double(kParameterCount, static_cast<double>(kLevelCount)));
  }
  pagmo::vector_double::size_type get_nix() const { return unit_cube ? 0 : kParameterCount; }
};

pagmo::vector_double decision_of(const ParameterLevels& levels, bool unit_cube) {
  pagmo::vector_double x(kParameterCount);
  for (std::size_t k = 0; k < x.size(); ++k)
    x[k] = unit_cube ? (levels[k] - 1.0) / (kLevelCount - 1) : static_cast<double>(levels[k]);
  return x;
}

PagmoSearchResult search(const PagmoSearchRequest& request) {
  auto state = std::make_shared<SearchState>();
  state->request = &request;
  const bool cmaes = request.cmaes;
  const unsigned seed = request.seed;
  pagmo::problem problem{LevelProblem{state, cmaes}};
  // The start levels, then uniform draws in the bounds, from the tuning seed.
  pagmo::population population{problem, 0u, seed};
  population.push_back(decision_of(request.start, cmaes));
  std::mt19937_64 rng(seed);
  const auto [low, high] = problem.get_bounds();
  for (unsigned i = 1; i < request.population; ++i) {
    pagmo::vector_double x(kParameterCount);
    for (std::size_t k = 0; k < x.size(); ++k)
      x[k] = cmaes ? std::uniform_real_distribution<double>(low[k], high[k])(rng)
                   : static_cast<double>(std::uniform_int_distribution<int>(1, kLevelCount)(rng));
    population.push_back(x);
  }
  // One generation per evolve call, so the budget is met exactly whatever the stopping rules
  // (CMA-ES keeps its state between calls with memory = true; its tolerances are 0 so a
  // collapsed search keeps sampling, mostly cached level sets, instead of stopping early).
  pagmo::algorithm algorithm =
      cmaes ? pagmo::algorithm{pagmo::cmaes(1, -1, -1, -1, -1, request.cmaes_sigma0, 0.0, 0.0, true, true, seed)}
            : pagmo::algorithm{pagmo::sga(1, .90, 1., 0.1, 2., 2u, "exponential", "polynomial", "tournament", seed)};
  while (state->evaluations < request.budget) population = algorithm.evolve(population);
  PagmoSearchResult best = state->best;
  best.candidates_scored = static_cast<int>(state->scored.size());
  best.evaluations = state->evaluations;
  return best;
}

}  // namespace
}  // namespace sfgm

// The entry point the core looks up (kPagmoSearchSymbol); its type is PagmoSearchFunction.
extern "C" __attribute__((visibility("default"))) void sfgm_pagmo_search(const sfgm::PagmoSearchRequest* request,
                                                                         sfgm::PagmoSearchResult* result) {
  *result = sfgm::search(*request);
}
