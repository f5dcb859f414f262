// _VectorEpisodes: VectorEpisodes with batched numpy arrays; sfgm.VectorEnv (sfgm/vector.py)
// is the class around it. The C++ threads step the episodes without the GIL into buffers of
// their own; the step's numpy arrays are made meanwhile and filled from them at the end.
#include <pybind11/stl.h>

#include <algorithm>
#include <cstring>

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
        arrays_(episodes_.fields(), rows()),
        no_final_obs_(read_only_zeros(arrays_.make())) {}

  pyb::dict reset(std::optional<std::uint64_t> seed) {
    {
      pyb::gil_scoped_release release;
      episodes_.reset(seed);
    }
    const ObsArrays obs = arrays_.make();
    copy_rows(episodes_.results().obs, obs);
    return obs.dict;
  }

  // The other threads step their episodes while this one makes the step's numpy arrays (with
  // the GIL); the results are then copied in (a few kilobytes).
  pyb::tuple step(const pyb::object& actions) {
    const std::vector<int> levels = levels_from(actions, rows());
    episodes_.start_step(levels.data());
    std::optional<Outputs> out;
    try {
      out.emplace(*this);
    } catch (...) {
      pyb::gil_scoped_release release;
      episodes_.finish_step();
      throw;
    }
    {
      pyb::gil_scoped_release release;
      episodes_.finish_step();
    }
    const BatchResults& r = episodes_.results();
    copy_rows(r.obs, out->obs);
    // Final observations only in a step where an episode ended (one in some hundreds): else the
    // same read-only zeros, no row of which the mask marks. 17 arrays fewer on most steps' path.
    pyb::dict final_obs = no_final_obs_.dict;
    if (std::any_of(r.ended.begin(), r.ended.end(), [](auto e) { return e != 0; })) {
      const ObsArrays fresh = arrays_.make();
      copy_rows(r.final_obs, fresh);
      final_obs = fresh.dict;
    }
    copy(r.reward, out->reward);
    copy(r.terminated, out->terminated);
    copy(r.truncated, out->truncated);
    copy(r.ended, out->ended);
    copy(r.status, out->status);
    copy(r.final_hash, out->final_hash);
    copy(r.final_seed, out->final_seed);
    pyb::dict info;
    info[keys_.final_observation] = final_obs;
    info[keys_.final_mask] = out->ended;
    info[keys_.status] = out->status;
    info[keys_.trajectory_hash] = out->final_hash;
    info[keys_.seed] = out->final_seed;
    return pyb::make_tuple(out->obs.dict, out->reward, out->terminated, out->truncated, info);
  }

  int size() const { return episodes_.size(); }
  int threads() const { return episodes_.threads(); }
  bool solo() const { return episodes_.solo(); }

 private:
  static std::vector<Scenario> load(const pyb::list& scenarios) {
    std::vector<Scenario> out;
    for (const pyb::handle& s : scenarios) out.push_back(scenario_from(s));
    return out;
  }
  std::size_t rows() const { return static_cast<std::size_t>(episodes_.size()); }
  // One step's fresh numpy arrays (a learner may keep the last ones).
  struct Outputs {
    explicit Outputs(const PyVector& v)
        : obs(v.arrays_.make()),
          reward(new_vector(v.types_.float64, v.n())),
          terminated(new_vector(v.types_.boolean, v.n())),
          truncated(new_vector(v.types_.boolean, v.n())),
          ended(new_vector(v.types_.boolean, v.n())),
          status(new_vector(v.types_.int32, v.n())),
          final_hash(new_vector(v.types_.uint64, v.n())),
          final_seed(new_vector(v.types_.uint64, v.n())) {}
    ObsArrays obs;
    pyb::array reward, terminated, truncated, ended, status, final_hash, final_seed;
  };
  pyb::ssize_t n() const { return static_cast<pyb::ssize_t>(rows()); }
  static void* data(const pyb::array& a) { return pyb::detail::array_proxy(a.ptr())->data; }
  template <class T>
  static void copy(const std::vector<T>& from, const pyb::array& to) {
    std::memcpy(data(to), from.data(), from.size() * sizeof(T));
  }
  void copy_rows(const std::vector<std::vector<unsigned char>>& from, const ObsArrays& to) const {
    for (std::size_t f = 0; f < from.size(); ++f) std::memcpy(to.buffers.fields[f], from[f].data(), from[f].size());
  }
  static ObsArrays read_only_zeros(ObsArrays a) {
    for (std::size_t f = 0; f < a.arrays.size(); ++f) {
      std::memset(a.buffers.fields[f], 0, static_cast<std::size_t>(a.arrays[f].nbytes()));
      a.arrays[f].attr("setflags")(pyb::arg("write") = false);
    }
    return a;
  }
  VectorEpisodes episodes_;
  ObsArrayMaker arrays_;
  ObsArrays no_final_obs_;  // info["final_observation"] of a step where nothing ended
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
      .def_property_readonly("threads", &PyVector::threads)
      .def_property_readonly("solo", &PyVector::solo);
  pyb::list names;
  for (EpisodeStatus s : {EpisodeStatus::running, EpisodeStatus::success, EpisodeStatus::collision,
                          EpisodeStatus::partner_lost, EpisodeStatus::timeout})
    names.append(status_name(s));
  m.attr("STATUS_NAMES") = names;
}

}  // namespace sfgm::py
