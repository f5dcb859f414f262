#include "app/python/arrays.hpp"

#include <cmath>

#include "app/python/guide_env.hpp"

namespace sfgm::py {

namespace pyb = pybind11;

pyb::dict ObsArrays::as_dict(const std::vector<ObsField>& fields) const {
  pyb::dict d;
  for (std::size_t f = 0; f < fields.size(); ++f) d[pyb::str(fields[f].name)] = arrays[f];
  return d;
}

ObsArrays make_obs_arrays(const std::vector<ObsField>& fields, std::optional<std::size_t> rows) {
  ObsArrays out;
  for (const ObsField& f : fields) {
    std::vector<pyb::ssize_t> shape;
    if (rows) shape.push_back(static_cast<pyb::ssize_t>(*rows));
    shape.push_back(f.length);
    pyb::array a;
    switch (f.type) {
      case ObsType::int64:
        a = pyb::array_t<std::int64_t>(shape);
        break;
      case ObsType::float32:
        a = pyb::array_t<float>(shape);
        break;
      case ObsType::float64:
        a = pyb::array_t<double>(shape);
        break;
    }
    out.buffers.fields.push_back(a.mutable_data());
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
