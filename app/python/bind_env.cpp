// _Episode: one GuideEpisode with numpy observations; sfgm.GuideEnv (sfgm/env.py) is the
// Gymnasium-style class around it.
#include <pybind11/stl.h>

#include "app/python/arrays.hpp"
#include "app/python/bindings.hpp"
#include "app/python/guide_env.hpp"
#include "core/model/state.hpp"
#include "core/sim/trajectory.hpp"

namespace sfgm::py {
namespace {

namespace pyb = pybind11;

pyb::tuple vec(const Vec2& v) { return pyb::make_tuple(v.x(), v.y()); }

pyb::dict reward_terms(const RewardTerms& r) {
  pyb::dict d;
  d["r_theta"] = r.r_theta;
  d["r_kappa"] = r.r_kappa;
  d["r_h"] = r.r_h;
  d["r_partner"] = r.r_partner;
  d["r_success"] = r.r_success;
  d["r_turn"] = r.r_turn;
  d["r_lag"] = r.r_lag;
  d["paper_total"] = r.paper_total();
  d["total"] = r.total();
  return d;
}

pyb::dict force_terms(const ForceBreakdown& f) {
  pyb::dict d;
  d["F_g"] = vec(f.F_g);
  d["F_kappa"] = vec(f.F_kappa);
  d["F_h"] = vec(f.F_h);
  d["F_nav"] = vec(f.F_nav);
  d["F_rho"] = vec(f.F_rho);
  d["F_alpha"] = vec(f.F_alpha);
  d["F_beta"] = vec(f.F_beta);
  d["F_coord"] = vec(f.F_coord);
  d["F_guide"] = vec(f.F_guide);
  return d;
}

class PyEpisode {
 public:
  PyEpisode(const pyb::object& scenario, const std::string& lrf, std::optional<int> max_steps)
      : episode_(scenario_from(scenario), lrf_from(lrf), max_steps),
        fields_(observation_fields(episode_.beam_count(), episode_.max_range_m())) {}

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
    return pyb::make_tuple(observation(), frame->reward.total(), end.terminated, end.truncated, info(frame));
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
    const ObsArrays a = make_obs_arrays(fields_, std::nullopt);
    fill_observation(episode_.episode().observation(), a.buffers);
    return a.as_dict(fields_);
  }

  // The step's terms (none after a reset) and, once the episode is over, its trajectory_hash.
  pyb::dict info(const Frame* frame) const {
    const Episode& e = episode_.episode();
    pyb::dict d;
    d["status"] = status_name(e.status());
    d["decisions"] = e.decisions();
    d["time_s"] = e.world().time_s();
    d["seed"] = episode_.seed();
    if (frame) {
      d["reward_terms"] = reward_terms(frame->reward);
      d["forces"] = force_terms(frame->forces);
      d["levels"] = frame->levels;
    }
    if (episode_.over()) d["trajectory_hash"] = episode_.hash();
    return d;
  }

  GuideEpisode episode_;
  std::vector<ObsField> fields_;
};

}  // namespace

void bind_env(pyb::module_& m) {
  pyb::class_<PyEpisode>(m, "_Episode")
      .def(pyb::init<const pyb::object&, const std::string&, std::optional<int>>(), pyb::arg("scenario"),
           pyb::arg("lrf"), pyb::arg("max_steps"))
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
