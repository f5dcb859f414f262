#pragma once
// Who runs the trials of `sfgm evaluate`: by default evaluate() on this machine's threads; the
// Python module's sweep (python3 -m sfgm.sweep) hands them to a Dask cluster as batches of
// evaluate_trials() and returns the very same results, so every file written is the same.
#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

#include "core/learn/evaluation.hpp"

namespace sfgm::cli {

using EvaluationRunner = std::function<std::vector<TrialResult>(
    const std::vector<Scenario>& scenarios, const std::vector<Method>& methods, const EvaluationConfig& config)>;

// `sfgm evaluate` with its trials run by `runner` (empty: evaluate()).
void add_evaluate_command(CLI::App& app, EvaluationRunner runner);

}  // namespace sfgm::cli
