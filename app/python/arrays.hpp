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
  pybind11::dict dict;  // field name -> array
};

// Makes the observation arrays of one step and their dict. A step makes fresh arrays (a learner
// may keep the last ones), so this is on every step's path: the dtypes and the dict's keys are
// made once, and each array is one call of numpy's constructor (pybind11's array_t(shape) builds
// shape and stride vectors and looks the dtype up each time).
class ObsArrayMaker {
 public:
  ObsArrayMaker(const std::vector<ObsField>& fields, std::optional<std::size_t> rows);
  ObsArrays make() const;

 private:
  std::vector<pybind11::dtype> dtypes_;
  std::vector<pybind11::str> keys_;
  std::vector<pybind11::ssize_t> lengths_;
  std::optional<std::size_t> rows_;
};

// A fresh 1-D numpy array of n elements of `dtype`, uninitialised.
pybind11::array new_vector(const pybind11::dtype& dtype, pybind11::ssize_t n);

// An action: 12 integer levels (a list, a tuple or a numpy array of ints, or of floats that are
// whole numbers), each 1..25; `rows` > 0 expects rows x 12. TypeError / ValueError otherwise.
std::vector<int> levels_from(const pybind11::handle& action, std::size_t rows);
ParameterLevels one_action(const pybind11::handle& action);

}  // namespace sfgm::py
