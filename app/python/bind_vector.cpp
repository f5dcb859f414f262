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
    pyb::array_t<double> reward(rows());
    pyb::array_t<bool> terminated(rows()), truncated(rows()), ended(rows());
    pyb::array_t<std::int32_t> status(rows());
    pyb::array_t<std::uint64_t> final_hash(rows()), final_seed(rows());
    BatchBuffers out{obs.buffers,
                     final_obs.buffers,
                     reward.mutable_data(),
                     terminated.mutable_data(),
                     truncated.mutable_data(),
                     ended.mutable_data(),
                     status.mutable_data(),
                     final_hash.mutable_data(),
                     final_seed.mutable_data()};
    {
      pyb::gil_scoped_release release;
      episodes_.step(levels.data(), out);
    }
    pyb::dict info;
    info["final_observation"] = final_obs.dict;
    info["_final_observation"] = ended;
    info["status"] = status;
    info["trajectory_hash"] = final_hash;
    info["seed"] = final_seed;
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
