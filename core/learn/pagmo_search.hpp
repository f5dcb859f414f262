#pragma once
// The boundary between the core and the pagmo2 tuning module (core/learn/pagmo_module). pagmo,
// Boost serialization and TBB cost a process ~35 MiB just by being loaded, so only a tuning
// that uses them loads the module (core/learn/tuning_module.cpp dlopens it): a bench, a
// training or the studio without tuning never maps them. The module knows nothing of
// scenarios or episodes; the core hands it the scoring as a callback.
#include <functional>

#include "core/model/parameters.hpp"

namespace sfgm {

struct PagmoSearchRequest {
  bool cmaes = true;  // else the simple genetic algorithm
  unsigned seed = 0;
  unsigned population = 16;
  int budget = 1000;  // fitness calls, repeated level sets included
  double cmaes_sigma0 = 0.3;
  ParameterLevels start{};  // the first member of the population (the mid levels)
  // The score of a level set (higher is better) and its success rate in %; may throw (a
  // cancelled tuning), which leaves the search through pagmo unchanged.
  std::function<double(const ParameterLevels&, double* success_percent)> score;
};

struct PagmoSearchResult {
  ParameterLevels levels{};
  double score = 0.0;
  double success_percent = 0.0;
  int candidates_scored = 0;  // distinct level sets
  int evaluations = 0;
};

// The module's one entry point, looked up by name (extern "C", so unmangled; pointers, so
// no C++ type crosses a C-linkage return).
using PagmoSearchFunction = void (*)(const PagmoSearchRequest* request, PagmoSearchResult* result);
inline constexpr const char* kPagmoSearchSymbol = "sfgm_pagmo_search";

}  // namespace sfgm
