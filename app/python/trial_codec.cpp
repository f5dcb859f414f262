#include "app/python/trial_codec.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace sfgm::py {
namespace {

constexpr std::uint32_t kMagic = 0x53464754;  // "SFGT", then the layout's version
constexpr std::uint32_t kVersion = 2;         // 2: the benchmark's measures

class Writer {
 public:
  template <typename T>
  void raw(const T& v) {
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void text(const std::string& s) {
    raw(static_cast<std::uint64_t>(s.size()));
    out_ += s;
  }
  void path(const std::vector<Vec2>& points) {
    raw(static_cast<std::uint64_t>(points.size()));
    for (const Vec2& p : points) raw(p.x()), raw(p.y());
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  template <typename T>
  T raw() {
    if (in_.size() - at_ < sizeof(T)) throw std::invalid_argument("encoded trials: truncated");
    T v;
    std::memcpy(&v, in_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string text() {
    const auto n = raw<std::uint64_t>();
    if (in_.size() - at_ < n) throw std::invalid_argument("encoded trials: truncated");
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::vector<Vec2> path() {
    const auto n = raw<std::uint64_t>();
    if ((in_.size() - at_) / 16 < n) throw std::invalid_argument("encoded trials: truncated");
    std::vector<Vec2> points(n);
    for (Vec2& p : points) {
      const double x = raw<double>();
      p = Vec2(x, raw<double>());
    }
    return points;
  }
  bool at_end() const { return at_ == in_.size(); }

 private:
  const std::string& in_;
  std::size_t at_ = 0;
};

void write_metrics(Writer& w, const EpisodeMetrics& m) {
  w.raw(m.success);
  w.text(m.status);
  for (double v :
       {m.time_s, m.heading_change_mean_deg, m.heading_change_std_deg, m.path_length_m, m.min_person_distance_m,
        m.intimate_time_s, m.personal_time_s, m.partner_distance_mean_m, m.partner_comfort_share, m.mean_jerk_mps3,
        m.planned_path_m, m.spl, m.time_ratio, m.min_ttc_s, m.ped_extra_time_s, m.partner_max_lag_m, m.wait_time_s})
    w.raw(v);
  for (int v : {m.smoothness, m.partner_lost_events, m.frames, m.non_robot_contacts, m.near_misses, m.give_ways})
    w.raw(v);
  w.raw(static_cast<std::uint64_t>(m.collisions_by_kind.size()));
  for (const auto& [kind, n] : m.collisions_by_kind) w.text(kind), w.raw(n);
}

EpisodeMetrics read_metrics(Reader& r) {
  EpisodeMetrics m;
  m.success = r.raw<bool>();
  m.status = r.text();
  for (double* v : {&m.time_s, &m.heading_change_mean_deg, &m.heading_change_std_deg, &m.path_length_m,
                    &m.min_person_distance_m, &m.intimate_time_s, &m.personal_time_s, &m.partner_distance_mean_m,
                    &m.partner_comfort_share, &m.mean_jerk_mps3, &m.planned_path_m, &m.spl, &m.time_ratio, &m.min_ttc_s,
                    &m.ped_extra_time_s, &m.partner_max_lag_m, &m.wait_time_s})
    *v = r.raw<double>();
  for (int* v : {&m.smoothness, &m.partner_lost_events, &m.frames, &m.non_robot_contacts, &m.near_misses, &m.give_ways})
    *v = r.raw<int>();
  const auto kinds = r.raw<std::uint64_t>();
  for (std::uint64_t k = 0; k < kinds; ++k) {
    std::string kind = r.text();
    m.collisions_by_kind[kind] = r.raw<int>();
  }
  return m;
}

}  // namespace

std::string encode_trials(const std::vector<TrialResult>& trials) {
  Writer w;
  w.raw(kMagic);
  w.raw(kVersion);
  w.raw(static_cast<std::uint64_t>(trials.size()));
  for (const TrialResult& t : trials) {
    w.text(t.scenario);
    w.text(t.method);
    w.raw(t.trial);
    w.raw(t.seed);
    write_metrics(w, t.metrics);
    w.raw(t.outcome.robot_arrived);
    w.raw(t.outcome.partner_arrived);
    w.text(t.outcome.failure_cause);
    w.raw(t.outcome.personal_edge_time_s);
    w.path(t.robot_path);
    w.path(t.partner_path);
  }
  return w.take();
}

std::vector<TrialResult> decode_trials(const std::string& bytes) {
  Reader r(bytes);
  if (r.raw<std::uint32_t>() != kMagic || r.raw<std::uint32_t>() != kVersion)
    throw std::invalid_argument("encoded trials: not this version's encoding");
  std::vector<TrialResult> trials(r.raw<std::uint64_t>());
  for (TrialResult& t : trials) {
    t.scenario = r.text();
    t.method = r.text();
    t.trial = r.raw<int>();
    t.seed = r.raw<std::uint64_t>();
    t.metrics = read_metrics(r);
    t.outcome.robot_arrived = r.raw<bool>();
    t.outcome.partner_arrived = r.raw<bool>();
    t.outcome.failure_cause = r.text();
    t.outcome.personal_edge_time_s = r.raw<double>();
    t.robot_path = r.path();
    t.partner_path = r.path();
  }
  if (!r.at_end()) throw std::invalid_argument("encoded trials: bytes left over");
  return trials;
}

}  // namespace sfgm::py
