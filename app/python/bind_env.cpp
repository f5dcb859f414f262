// _Episode: one GuideEpisode with numpy observations; sfgm.GuideEnv (sfgm/env.py) is the
// Gymnasium-style class around it.
#include <pybind11/stl.h>
#include <time.h>

#include "app/python/arrays.hpp"
#include "app/python/bindings.hpp"
#include "app/python/guide_env.hpp"
#include "core/model/state.hpp"
#include "core/sim/trajectory.hpp"

namespace sfgm::py {
namespace {

namespace pyb = pybind11;

// The info dicts are built with Python's C API: a step makes some 40 objects (its terms and
// forces), and pybind11's item accessors cost several times PyDict_SetItem each.
PyObject* checked(PyObject* o) {
  if (!o) throw pyb::error_already_set();
  return o;
}

// d[key] = value, the reference to value taken over.
void put(const pyb::dict& d, const pyb::str& key, PyObject* value) {
  const int failed = PyDict_SetItem(d.ptr(), key.ptr(), checked(value));
  Py_DECREF(value);
  if (failed) throw pyb::error_already_set();
}

PyObject* xy(const Vec2& v) {
  const pyb::object x = pyb::reinterpret_steal<pyb::object>(checked(PyFloat_FromDouble(v.x())));
  const pyb::object y = pyb::reinterpret_steal<pyb::object>(checked(PyFloat_FromDouble(v.y())));
  return PyTuple_Pack(2, x.ptr(), y.ptr());
}

// The info dict's keys and status names, made once per env: a step then builds its dicts
// without making a string.
struct InfoKeys {
  pyb::str status{"status"}, decisions{"decisions"}, time_s{"time_s"}, seed{"seed"}, reward_terms{"reward_terms"},
      forces{"forces"}, trajectory_hash{"trajectory_hash"};
  std::vector<pyb::str> reward_names, force_names, status_names;
  InfoKeys() {
    for (const char* n :
         {"r_theta", "r_kappa", "r_h", "r_partner", "r_success", "r_turn", "r_lag", "paper_total", "total"})
      reward_names.emplace_back(n);
    for (const char* n : {"F_g", "F_kappa", "F_h", "F_nav", "F_rho", "F_alpha", "F_beta", "F_coord", "F_guide"})
      force_names.emplace_back(n);
    for (EpisodeStatus s : {EpisodeStatus::running, EpisodeStatus::success, EpisodeStatus::collision,
                            EpisodeStatus::partner_lost, EpisodeStatus::timeout})
      status_names.emplace_back(status_name(s));
  }
};

// The terms of eq. 20 and the guide's, and their sums.
pyb::dict reward_terms(const InfoKeys& k, const RewardTerms& r) {
  pyb::dict d;
  const double values[] = {r.r_theta, r.r_kappa, r.r_h,           r.r_partner, r.r_success,
                           r.r_turn,  r.r_lag,   r.paper_total(), r.total()};
  for (std::size_t i = 0; i < k.reward_names.size(); ++i) put(d, k.reward_names[i], PyFloat_FromDouble(values[i]));
  return d;
}

// The forces of eq. 1-15 as (x, y) in N.
pyb::dict force_terms(const InfoKeys& k, const ForceBreakdown& f) {
  pyb::dict d;
  const Vec2* values[] = {&f.F_g,     &f.F_kappa, &f.F_h,     &f.F_nav,  &f.F_rho,
                          &f.F_alpha, &f.F_beta,  &f.F_coord, &f.F_guide};
  for (std::size_t i = 0; i < k.force_names.size(); ++i) put(d, k.force_names[i], xy(*values[i]));
  return d;
}

class PyEpisode {
 public:
  PyEpisode(const pyb::object& scenario, const std::string& lrf, std::optional<int> max_steps, bool record)
      : episode_(scenario_from(scenario), lrf_from(lrf), max_steps, record),
        fields_(observation_fields(episode_.beam_count(), episode_.max_range_m())),
        arrays_(fields_, std::nullopt) {}

  pyb::tuple reset(std::optional<std::uint64_t> seed) {
    {
      pyb::gil_scoped_release release;
      episode_.reset(seed);
    }
    return pyb::make_tuple(observation(), info(nullptr));
  }

  pyb::tuple step(const pyb::object& action) {
    const ParameterLevels levels = one_action(action);
    if (!episode_.started()) throw pyb::value_error("step() before reset()");
    if (episode_.over()) throw pyb::value_error("step() after the episode ended: call reset()");
    const Frame* frame = nullptr;
    {
      pyb::gil_scoped_release release;
      frame = &episode_.step(levels);
    }
    const StepEnd end = episode_.end();
    pyb::tuple out(5);
    PyTuple_SET_ITEM(out.ptr(), 0, observation().release().ptr());
    PyTuple_SET_ITEM(out.ptr(), 1, checked(PyFloat_FromDouble(frame->reward.total())));
    PyTuple_SET_ITEM(out.ptr(), 2, pyb::bool_(end.terminated).release().ptr());
    PyTuple_SET_ITEM(out.ptr(), 3, pyb::bool_(end.truncated).release().ptr());
    PyTuple_SET_ITEM(out.ptr(), 4, info(frame).release().ptr());
    return out;
  }

  pyb::list fields() const {
    pyb::list out;
    for (const ObsField& f : fields_) {
      const char* dtype = f.type == ObsType::int64 ? "int64" : f.type == ObsType::float32 ? "float32" : "float64";
      out.append(pyb::make_tuple(f.name, dtype, f.length, f.low, f.high));
    }
    return out;
  }
  std::string scenario_name() const { return episode_.scenario().name; }
  std::uint64_t scenario_seed() const { return episode_.scenario().seed; }
  double time_limit_s() const { return episode_.scenario().time_limit_s; }

 private:
  pyb::dict observation() const {
    const ObsArrays a = arrays_.make();
    fill_observation(episode_.episode().observation(), a.buffers);
    return a.dict;
  }

  // The step's terms (none after a reset) and, once the episode is over, its trajectory_hash.
  pyb::dict info(const Frame* frame) const {
    const Episode& e = episode_.episode();
    pyb::dict d;
    put(d, keys_.status, keys_.status_names[static_cast<std::size_t>(e.status())].inc_ref().ptr());
    put(d, keys_.decisions, PyLong_FromLong(e.decisions()));
    put(d, keys_.time_s, PyFloat_FromDouble(e.world().time_s()));
    put(d, keys_.seed, PyLong_FromUnsignedLongLong(episode_.seed()));
    if (frame) {
      put(d, keys_.reward_terms, reward_terms(keys_, frame->reward).release().ptr());
      put(d, keys_.forces, force_terms(keys_, frame->forces).release().ptr());
    }
    if (episode_.over())
      if (const std::optional<std::uint64_t> h = episode_.hash())
        put(d, keys_.trajectory_hash, PyLong_FromUnsignedLongLong(*h));
    return d;
  }

  GuideEpisode episode_;
  std::vector<ObsField> fields_;
  ObsArrayMaker arrays_;
  InfoKeys keys_;
};

// `sfgm bench`'s loop (app/cli/cmd_bench.cpp: mid levels, episodes of seeds 1, 2, ..., one
// global path per scenario, no frames recorded) for `cpu_s` of this thread's CPU time; with
// `as_run`, every frame recorded and each episode's trajectory_hash computed, as `sfgm run
// --json` does. The references GuideEnv.step is measured against, in the same process and run.
pyb::tuple bench_decisions(const pyb::object& scenario_arg, double cpu_s, bool as_run) {
  const Scenario scenario = scenario_from(scenario_arg);
  EpisodeConfig config;
  config.record_frames = as_run;
  config.plan_cache = std::make_shared<PlanCache>();
  const Decision mid = Decision::of_levels(mid_levels());
  const auto cpu_now = [] {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  long decisions = 0;
  double used_s = 0.0;
  std::uint64_t hashes = 0;  // kept, so the hashing is not optimised away
  {
    pyb::gil_scoped_release release;
    const double start = cpu_now();
    for (std::uint64_t seed = 1; cpu_now() - start < cpu_s; ++seed) {
      Episode episode(scenario, seed, config);
      for (; !episode.done(); ++decisions) episode.step(mid);
      if (as_run) hashes ^= trajectory_hash(episode.trajectory());
    }
    used_s = cpu_now() - start;
  }
  return pyb::make_tuple(decisions, used_s, hashes);
}

}  // namespace

void bind_env(pyb::module_& m) {
  m.def("_bench_decisions", &bench_decisions, pyb::arg("scenario"), pyb::arg("cpu_s"), pyb::arg("as_run"));
  pyb::class_<PyEpisode>(m, "_Episode")
      .def(pyb::init<const pyb::object&, const std::string&, std::optional<int>, bool>(), pyb::arg("scenario"),
           pyb::arg("lrf"), pyb::arg("max_steps"), pyb::arg("record"))
      .def("reset", &PyEpisode::reset, pyb::arg("seed"))
      .def("step", &PyEpisode::step, pyb::arg("action"))
      .def("fields", &PyEpisode::fields)
      .def_property_readonly("scenario_name", &PyEpisode::scenario_name)
      .def_property_readonly("scenario_seed", &PyEpisode::scenario_seed)
      .def_property_readonly("time_limit_s", &PyEpisode::time_limit_s);
  m.def("mid_levels", [] { return mid_levels(); });
  m.def("parameter_names", [] {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < kParameterCount; ++i) names.emplace_back(parameter_name(parameter_at(i)));
    return names;
  });
  m.attr("LEVEL_COUNT") = kLevelCount;
  m.attr("STATE_COUNT") = kStateCount;
}

}  // namespace sfgm::py
