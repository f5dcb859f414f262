#pragma once
// numpy arrays for the observation fields (observation.hpp): fresh arrays of `rows` rows (none:
// one episode's, without a batch axis), and the raw buffers fill_observation writes into.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <vector>

#include "app/python/observation.hpp"
#include "core/model/parameters.hpp"

namespace sfgm::py {

struct ObsArrays {
  std::vector<pybind11::array> arrays;
  ObsBuffers buffers;
  pybind11::dict as_dict(const std::vector<ObsField>& fields) const;
};
ObsArrays make_obs_arrays(const std::vector<ObsField>& fields, std::optional<std::size_t> rows);

// An action: 12 integer levels (a list, a tuple or a numpy array of ints, or of floats that are
// whole numbers), each 1..25; `rows` > 0 expects rows x 12. TypeError / ValueError otherwise.
std::vector<int> levels_from(const pybind11::handle& action, std::size_t rows);
ParameterLevels one_action(const pybind11::handle& action);

}  // namespace sfgm::py
