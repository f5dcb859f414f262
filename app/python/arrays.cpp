#include "app/python/arrays.hpp"

#include <cmath>

#include "app/python/guide_env.hpp"

namespace sfgm::py {

namespace pyb = pybind11;

namespace {

pyb::dtype dtype_of(ObsType t) {
  switch (t) {
    case ObsType::int64:
      return pyb::dtype::of<std::int64_t>();
    case ObsType::float32:
      return pyb::dtype::of<float>();
    case ObsType::float64:
      break;
  }
  return pyb::dtype::of<double>();
}

pyb::array new_array(const pyb::dtype& dtype, int ndim, pyb::ssize_t* shape) {
  const auto& api = pyb::detail::npy_api::get();
  // PyArray_NewFromDescr steals a reference to the dtype.
  PyObject* a =
      api.PyArray_NewFromDescr_(api.PyArray_Type_, dtype.inc_ref().ptr(), ndim, shape, nullptr, nullptr, 0, nullptr);
  if (!a) throw pyb::error_already_set();
  return pyb::reinterpret_steal<pyb::array>(a);
}

}  // namespace

pyb::array new_vector(const pyb::dtype& dtype, pyb::ssize_t n) { return new_array(dtype, 1, &n); }

ObsArrayMaker::ObsArrayMaker(const std::vector<ObsField>& fields, std::optional<std::size_t> rows) : rows_(rows) {
  for (const ObsField& f : fields) {
    dtypes_.push_back(dtype_of(f.type));
    keys_.emplace_back(f.name);
    lengths_.push_back(f.length);
  }
}

ObsArrays ObsArrayMaker::make() const {
  ObsArrays out;
  out.arrays.reserve(dtypes_.size());
  out.buffers.fields.reserve(dtypes_.size());
  for (std::size_t f = 0; f < dtypes_.size(); ++f) {
    pyb::ssize_t shape[2] = {static_cast<pyb::ssize_t>(rows_.value_or(0)), lengths_[f]};
    pyb::array a = rows_ ? new_array(dtypes_[f], 2, shape) : new_array(dtypes_[f], 1, shape + 1);
    out.buffers.fields.push_back(pyb::detail::array_proxy(a.ptr())->data);
    if (PyDict_SetItem(out.dict.ptr(), keys_[f].ptr(), a.ptr()) != 0) throw pyb::error_already_set();
    out.arrays.push_back(std::move(a));
  }
  return out;
}

std::vector<int> levels_from(const pyb::handle& action, std::size_t rows) {
  const pyb::array a = pyb::array::ensure(action);
  if (!a) throw pyb::type_error("an action is 12 integer levels 1..25 (a list or a numpy array)");
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u' && kind != 'f')
    throw pyb::type_error("an action is 12 integer levels 1..25, not an array of dtype " +
                          std::string(pyb::str(a.dtype())));
  const std::size_t expected = (rows ? rows : 1) * kParameterCount;
  const bool shape_ok = rows ? (a.ndim() == 2 && a.shape(0) == static_cast<pyb::ssize_t>(rows) &&
                                a.shape(1) == static_cast<pyb::ssize_t>(kParameterCount))
                             : (a.ndim() == 1 && a.shape(0) == static_cast<pyb::ssize_t>(kParameterCount));
  if (!shape_ok)
    throw pyb::value_error(rows ? "actions must have shape (" + std::to_string(rows) + ", 12)"
                                : "an action is 12 levels, shape (12,)");
  const auto values = pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>::ensure(a);
  std::vector<int> out(expected);
  const double* v = values.data();
  for (std::size_t i = 0; i < expected; ++i) {
    if (v[i] != std::floor(v[i]) || v[i] < 1 || v[i] > kLevelCount)
      throw pyb::value_error(
          "action[" + std::to_string(i) + "] (" + std::string(parameter_name(parameter_at(i % kParameterCount))) +
          ") is " + std::string(pyb::str(pyb::float_(v[i]))) + ", not a level 1.." + std::to_string(kLevelCount));
    out[i] = static_cast<int>(v[i]);
  }
  return out;
}

ParameterLevels one_action(const pyb::handle& action) {
  // The common case read in place: a numpy int64 vector of 12 (what action_space.sample and
  // mid_levels() give).
  if (pyb::isinstance<pyb::array_t<std::int64_t>>(action)) {
    const auto a = pyb::reinterpret_borrow<pyb::array_t<std::int64_t>>(action);
    if (a.ndim() == 1 && a.shape(0) == static_cast<pyb::ssize_t>(kParameterCount)) {
      ParameterLevels levels{};
      bool good = true;
      for (std::size_t i = 0; i < kParameterCount; ++i) {
        const std::int64_t v = a.at(static_cast<pyb::ssize_t>(i));
        good = good && v >= 1 && v <= kLevelCount;
        levels[i] = static_cast<int>(v);
      }
      if (good) return levels;
    }
  }
  const std::vector<int> l = levels_from(action, 0);
  ParameterLevels levels{};
  std::copy(l.begin(), l.end(), levels.begin());
  return levels;
}

}  // namespace sfgm::py
