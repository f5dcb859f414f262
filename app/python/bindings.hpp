#pragma once
// The parts of the _sfgm extension module, each registered from its own file.
#include <pybind11/pybind11.h>

#include "core/base/scenario.hpp"
#include "core/sim/lrf_scan.hpp"

namespace sfgm::py {

void bind_env(pybind11::module_& m);     // bind_env.cpp: _Episode
void bind_vector(pybind11::module_& m);  // bind_vector.cpp: _VectorEpisodes
void bind_cli(pybind11::module_& m);     // bind_cli.cpp: the CLI's evaluate and train

// A scenario given as a path (str or os.PathLike) or as a parsed dict (the JSON document);
// throws FileError with every located problem.
Scenario scenario_from(const pybind11::handle& scenario);
LrfMethod lrf_from(const std::string& name);

}  // namespace sfgm::py
