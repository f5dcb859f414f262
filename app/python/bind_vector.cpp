// _VectorEpisodes: VectorEpisodes with batched numpy arrays; sfgm.VectorEnv (sfgm/vector.py)
// is the class around it. The arrays are made with the GIL held, then filled by the C++ threads
// without it.
#include <pybind11/stl.h>

#include "app/python/arrays.hpp"
#include "app/python/bindings.hpp"
#include "app/python/vector_env.hpp"

namespace sfgm::py {
namespace {

namespace pyb = pybind11;

class PyVector {
 public:
  PyVector(const pyb::list& scenarios, int n, std::uint64_t seed, int threads, const std::string& lrf,
           std::optional<int> max_steps, bool record)
      : episodes_(load(scenarios), n, seed, threads, lrf_from(lrf), max_steps, record),
        arrays_(episodes_.fields(), rows()) {}

  pyb::dict reset(std::optional<std::uint64_t> seed) {
    const ObsArrays obs = arrays_.make();
    {
      pyb::gil_scoped_release release;
      episodes_.reset(seed, obs.buffers);
    }
    return obs.dict;
  }

  pyb::tuple step(const pyb::object& actions) {
    const std::vector<int> levels = levels_from(actions, rows());
    const ObsArrays obs = arrays_.make();
    const ObsArrays final_obs = arrays_.make();
    const auto n = static_cast<pyb::ssize_t>(rows());
    const pyb::array reward = new_vector(types_.float64, n), terminated = new_vector(types_.boolean, n),
                     truncated = new_vector(types_.boolean, n), ended = new_vector(types_.boolean, n),
                     status = new_vector(types_.int32, n), final_hash = new_vector(types_.uint64, n),
                     final_seed = new_vector(types_.uint64, n);
    const auto data = [](const pyb::array& a) { return pyb::detail::array_proxy(a.ptr())->data; };
    BatchBuffers out{obs.buffers,
                     final_obs.buffers,
                     reinterpret_cast<double*>(data(reward)),
                     reinterpret_cast<bool*>(data(terminated)),
                     reinterpret_cast<bool*>(data(truncated)),
                     reinterpret_cast<bool*>(data(ended)),
                     reinterpret_cast<std::int32_t*>(data(status)),
                     reinterpret_cast<std::uint64_t*>(data(final_hash)),
                     reinterpret_cast<std::uint64_t*>(data(final_seed))};
    {
      pyb::gil_scoped_release release;
      episodes_.step(levels.data(), out);
    }
    pyb::dict info;
    info[keys_.final_observation] = final_obs.dict;
    info[keys_.final_mask] = ended;
    info[keys_.status] = status;
    info[keys_.trajectory_hash] = final_hash;
    info[keys_.seed] = final_seed;
    return pyb::make_tuple(obs.dict, reward, terminated, truncated, info);
  }

  int size() const { return episodes_.size(); }
  int threads() const { return episodes_.threads(); }

 private:
  static std::vector<Scenario> load(const pyb::list& scenarios) {
    std::vector<Scenario> out;
    for (const pyb::handle& s : scenarios) out.push_back(scenario_from(s));
    return out;
  }
  std::size_t rows() const { return static_cast<std::size_t>(episodes_.size()); }
  VectorEpisodes episodes_;
  ObsArrayMaker arrays_;
  // Made once: each step makes seven arrays of these and an info dict of these keys.
  struct {
    pyb::dtype float64 = pyb::dtype::of<double>(), boolean = pyb::dtype::of<bool>(),
               int32 = pyb::dtype::of<std::int32_t>(), uint64 = pyb::dtype::of<std::uint64_t>();
  } types_;
  struct {
    pyb::str final_observation{"final_observation"}, final_mask{"_final_observation"}, status{"status"},
        trajectory_hash{"trajectory_hash"}, seed{"seed"};
  } keys_;
};

}  // namespace

void bind_vector(pyb::module_& m) {
  pyb::class_<PyVector>(m, "_VectorEpisodes")
      .def(pyb::init<const pyb::list&, int, std::uint64_t, int, const std::string&, std::optional<int>, bool>(),
           pyb::arg("scenarios"), pyb::arg("n"), pyb::arg("seed"), pyb::arg("threads"), pyb::arg("lrf"),
           pyb::arg("max_steps"), pyb::arg("record"))
      .def("reset", &PyVector::reset, pyb::arg("seed"))
      .def("step", &PyVector::step, pyb::arg("actions"))
      .def_property_readonly("size", &PyVector::size)
      .def_property_readonly("threads", &PyVector::threads);
  pyb::list names;
  for (EpisodeStatus s : {EpisodeStatus::running, EpisodeStatus::success, EpisodeStatus::collision,
                          EpisodeStatus::partner_lost, EpisodeStatus::timeout})
    names.append(status_name(s));
  m.attr("STATUS_NAMES") = names;
}

}  // namespace sfgm::py
