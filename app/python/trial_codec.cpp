#include "app/python/trial_codec.hpp"

#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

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

using CollisionCounts = std::map<std::string, int>;

// The metrics' layout (version 2): the fields of EpisodeMetrics::members() grouped by type,
// bool, text, double, int, then the collision counts, each group in members() order.
template <class T, class F>
void for_each_field_of_type(F&& f) {
  for_each_metric_field([&](const auto& field) {
    using Field = std::decay_t<decltype(std::declval<EpisodeMetrics&>().*field.member)>;
    static_assert(std::is_same_v<Field, bool> || std::is_same_v<Field, std::string> || std::is_same_v<Field, double> ||
                      std::is_same_v<Field, int> || std::is_same_v<Field, CollisionCounts>,
                  "a metric of a type the trial codec does not encode");
    if constexpr (std::is_same_v<Field, T>) f(field.member);
  });
}

void write_metrics(Writer& w, const EpisodeMetrics& m) {
  for_each_field_of_type<bool>([&](auto member) { w.raw(m.*member); });
  for_each_field_of_type<std::string>([&](auto member) { w.text(m.*member); });
  for_each_field_of_type<double>([&](auto member) { w.raw(m.*member); });
  for_each_field_of_type<int>([&](auto member) { w.raw(m.*member); });
  for_each_field_of_type<CollisionCounts>([&](auto member) {
    w.raw(static_cast<std::uint64_t>((m.*member).size()));
    for (const auto& [kind, n] : m.*member) w.text(kind), w.raw(n);
  });
}

EpisodeMetrics read_metrics(Reader& r) {
  EpisodeMetrics m;
  for_each_field_of_type<bool>([&](auto member) { m.*member = r.raw<bool>(); });
  for_each_field_of_type<std::string>([&](auto member) { m.*member = r.text(); });
  for_each_field_of_type<double>([&](auto member) { m.*member = r.raw<double>(); });
  for_each_field_of_type<int>([&](auto member) { m.*member = r.raw<int>(); });
  for_each_field_of_type<CollisionCounts>([&](auto member) {
    const auto kinds = r.raw<std::uint64_t>();
    for (std::uint64_t k = 0; k < kinds; ++k) {
      std::string kind = r.text();
      (m.*member)[kind] = r.raw<int>();
    }
  });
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
