// The JSON Lines recording: a lossless round trip field by field (doubles bit for bit,
// so trajectory_hash agrees), and truncated or corrupted files refused with their line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/atomic_file.hpp"
#include "core/io/scenario_io.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/sim/episode.hpp"

namespace sfgm {
namespace {

namespace fs = std::filesystem;

// A scratch folder removed when the test ends.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(fs::temp_directory_path() / ("sfgm-trajectory-io-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  fs::path operator/(const std::string& file) const { return path_ / file; }

 private:
  fs::path path_;
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Awkward doubles: random bit patterns over the whole exponent range, plus specials.
class Awkward {
 public:
  explicit Awkward(std::uint64_t seed) : rng_(seed) {}
  double next() {
    ++count_;
    switch (count_ % 9) {
      case 0:
        return 0.1;
      case 1:
        return -0.0;
      case 2:
        return std::numeric_limits<double>::denorm_min() * static_cast<double>(count_);
      case 3:
        return std::nextafter(1.0, 2.0);
      case 4:
        return kPi * 1e-300;
      default: {
        double d;
        do {
          const std::uint64_t bits = rng_();
          std::memcpy(&d, &bits, sizeof d);
        } while (!std::isfinite(d));
        return d;
      }
    }
  }
  Vec2 vec() {
    const double x = next();
    return {x, next()};
  }
  float range() {
    // Mostly random floats in the LRF's span, sometimes arbitrary finite bit patterns.
    if (++count_ % 5 == 0) {
      float f;
      do {
        const auto bits = static_cast<std::uint32_t>(rng_());
        std::memcpy(&f, &bits, sizeof f);
      } while (!std::isfinite(f));
      return f;
    }
    return std::uniform_real_distribution<float>(0.02f, 30.0f)(rng_);
  }
  Mt19937_64& rng() { return rng_; }

 private:
  Mt19937_64 rng_;
  std::uint64_t count_ = 0;
};

AgentState agent(Awkward& a) {
  AgentState s;
  s.position = a.vec();
  s.velocity = a.vec();
  s.heading_rad = a.next();
  s.radius_m = a.next();
  return s;
}

Frame synthetic_frame(int index, Awkward& a) {
  Frame f;
  f.index = index;
  f.time_s = 0.1 * index;
  f.robot = agent(a);
  f.robot_forward_mps = a.next();
  f.robot_turn_rps = a.next();
  f.partner = agent(a);
  f.partner_features = {a.next(), a.next(), a.next(), a.next(), a.next(), a.next(), a.next()};
  for (int i = 0; i < index % 3 + 1; ++i) f.people.push_back(agent(a));
  ForceBreakdown& b = f.forces;
  for (Vec2* v : {&b.F_g, &b.F_kappa, &b.F_h, &b.F_nav, &b.F_rho, &b.F_alpha, &b.F_beta, &b.F_coord, &b.F_guide,
                  &b.f_soc_kappa, &b.f_phy_kappa, &b.f_soc_h, &b.f_phy_h, &b.f_soc_rho, &b.f_phy_rho}) {
    *v = a.vec();
  }
  for (double* d : {&b.d_R_kappa, &b.r_R_kappa, &b.phi_kappa_rad, &b.omega_kappa, &b.d_R_h, &b.r_R_h, &b.phi_h_rad,
                    &b.omega_h, &b.d_R_rho, &b.phi_rho_rad, &b.alpha_rad, &b.beta_rad}) {
    *d = a.next();
  }
  b.d_R_h = std::numeric_limits<double>::infinity();  // "no static obstacle" style value
  b.phi_h_rad = -std::numeric_limits<double>::infinity();
  b.kappa_active = index % 2 == 0;
  b.h_active = true;
  b.partner_present = index % 2 == 1;
  f.desired_velocity = a.vec();
  f.local_goal = a.vec();
  for (std::size_t i = 0; i < kParameterCount; ++i) f.parameters.set(parameter_at(i), a.next());
  for (std::size_t i = 0; i < kParameterCount; ++i) f.levels[i] = static_cast<int>(1 + (i * 7 + index) % 25);
  f.state_index = 43199u - static_cast<std::uint32_t>(index);
  f.reward = {a.next(), a.next(), a.next(), a.next(), a.next()};
  f.scan.sensor = {a.vec(), a.next()};
  f.scan.max_range_m = 5.6;
  f.scan.field_of_view_rad = 240.0 * kPi / 180.0;
  for (int i = 0; i < 683; ++i) {
    f.scan.ranges_m.push_back(i == 0 ? 0.1f : i == 1 ? 5.6f : a.range());
    f.scan.hit_kinds.push_back(static_cast<HitKind>(i % 4));
  }
  if (index == 1) {
    CollisionEvent e;
    e.time_s = a.next();
    e.a = {BodyKind::robot, 0};
    e.b = {BodyKind::obstacle, 4};
    e.point = a.vec();
    f.collisions.push_back(e);
    e.a = {BodyKind::person, 2};
    e.b = {BodyKind::partner, 0};
    f.collisions.push_back(e);
  }
  // The optional keys: people's forces in frames 1 and 3, a hand (on a person, then the
  // partner) in frames 2 and 3; frame 0 has neither, as older recordings.
  if (index % 2 == 1)
    for (std::size_t i = 0; i < f.people.size(); ++i)
      f.people_forces.push_back({a.vec(), a.vec(), a.vec(), a.vec(), a.vec()});
  // The scenario's one person first, then people replayed from a recorded track (scenario
  // format 3), with large ids.
  for (std::size_t i = 1; i < f.people.size(); ++i) f.track_ids.push_back((std::int64_t{1} << 40) + std::int64_t(i));
  if (index >= 2) {
    Hand h;
    h.agent = index == 2 ? Hand::Agent::person : Hand::Agent::partner;
    h.person = index == 2 ? 1 : 0;
    h.target_m = a.vec();
    h.time_constant_s = 0.15;
    h.max_speed_mps = 3.0;
    f.hand = h;
  }
  return f;
}

Trajectory synthetic_trajectory() {
  Awkward a(20240601);
  Trajectory t;
  t.scenario_name = "io_roundtrip";
  t.seed = 0xfedcba9876543210ULL;  // needs all 64 bits
  t.decision_period_s = 0.1;
  t.head_model = HeadModel::sigmoid_turn;
  for (int i = 0; i < 4; ++i) t.frames.push_back(synthetic_frame(i, a));
  t.status = EpisodeStatus::partner_lost;
  t.end_time_s = 0.4;
  return t;
}

Scenario synthetic_scenario() {
  Scenario s;
  s.name = "io_roundtrip";
  s.description = "a small world for the recording test";
  s.bounds = {{0.0, 0.0}, {20.0, 10.0}};
  s.obstacles.push_back(BoxObstacle{{10.0, 5.0}, {1.0, 0.5}, 0.25});
  s.obstacles.push_back(CircleObstacle{{15.0, 2.0}, 0.75});
  s.robot_start = {{3.0, 5.0}, 0.0};
  s.goal = {{18.0, 5.0}, 0.5};
  s.partner.start = {1.5, 5.0};
  PersonSpec walker;
  walker.name = "walker";
  walker.kind = PersonKind::route;
  walker.start = {6.0, 8.0};
  walker.waypoints = {{6.0, 2.0}, {12.0, 2.0}};
  walker.speed_mps = 0.9;
  s.people.push_back(walker);
  s.time_limit_s = 45.0;
  s.seed = 99;
  return s;
}

void expect_same(const Vec2& a, const Vec2& b, const std::string& what) {
  EXPECT_TRUE(same_bits(a.x(), b.x()) && same_bits(a.y(), b.y())) << what;
}

void expect_same(const AgentState& a, const AgentState& b, const std::string& what) {
  expect_same(a.position, b.position, what + ".position");
  expect_same(a.velocity, b.velocity, what + ".velocity");
  EXPECT_TRUE(same_bits(a.heading_rad, b.heading_rad)) << what;
  EXPECT_TRUE(same_bits(a.radius_m, b.radius_m)) << what;
}

void expect_same(const Frame& a, const Frame& b) {
  const std::string at = "frame " + std::to_string(a.index);
  EXPECT_EQ(a.index, b.index);
  EXPECT_TRUE(same_bits(a.time_s, b.time_s)) << at;
  expect_same(a.robot, b.robot, at + " robot");
  EXPECT_TRUE(same_bits(a.robot_forward_mps, b.robot_forward_mps)) << at;
  EXPECT_TRUE(same_bits(a.robot_turn_rps, b.robot_turn_rps)) << at;
  expect_same(a.partner, b.partner, at + " partner");
  const PartnerFeatures &pa = a.partner_features, &pb = b.partner_features;
  for (auto m :
       {&PartnerFeatures::rho_m, &PartnerFeatures::alpha_rad, &PartnerFeatures::beta_rad, &PartnerFeatures::phi_rad,
        &PartnerFeatures::movement_direction_rad, &PartnerFeatures::head_direction_rad, &PartnerFeatures::speed_mps}) {
    EXPECT_TRUE(same_bits(pa.*m, pb.*m)) << at << " partner features";
  }
  ASSERT_EQ(a.people.size(), b.people.size()) << at;
  for (std::size_t i = 0; i < a.people.size(); ++i) expect_same(a.people[i], b.people[i], at + " person");
  EXPECT_EQ(a.track_ids, b.track_ids) << at;
  const ForceBreakdown &fa = a.forces, &fb = b.forces;
  for (auto m :
       {&ForceBreakdown::F_g, &ForceBreakdown::F_kappa, &ForceBreakdown::F_h, &ForceBreakdown::F_nav,
        &ForceBreakdown::F_rho, &ForceBreakdown::F_alpha, &ForceBreakdown::F_beta, &ForceBreakdown::F_coord,
        &ForceBreakdown::F_guide, &ForceBreakdown::f_soc_kappa, &ForceBreakdown::f_phy_kappa, &ForceBreakdown::f_soc_h,
        &ForceBreakdown::f_phy_h, &ForceBreakdown::f_soc_rho, &ForceBreakdown::f_phy_rho}) {
    expect_same(fa.*m, fb.*m, at + " force");
  }
  for (auto m : {&ForceBreakdown::d_R_kappa, &ForceBreakdown::r_R_kappa, &ForceBreakdown::phi_kappa_rad,
                 &ForceBreakdown::omega_kappa, &ForceBreakdown::d_R_h, &ForceBreakdown::r_R_h,
                 &ForceBreakdown::phi_h_rad, &ForceBreakdown::omega_h, &ForceBreakdown::d_R_rho,
                 &ForceBreakdown::phi_rho_rad, &ForceBreakdown::alpha_rad, &ForceBreakdown::beta_rad}) {
    EXPECT_TRUE(same_bits(fa.*m, fb.*m)) << at << " force scalar";
  }
  EXPECT_EQ(fa.kappa_active, fb.kappa_active);
  EXPECT_EQ(fa.h_active, fb.h_active);
  EXPECT_EQ(fa.partner_present, fb.partner_present);
  expect_same(a.desired_velocity, b.desired_velocity, at + " desired velocity");
  expect_same(a.local_goal, b.local_goal, at + " local goal");
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    EXPECT_TRUE(same_bits(a.parameters.get(parameter_at(i)), b.parameters.get(parameter_at(i))))
        << at << " " << parameter_name(parameter_at(i));
  }
  EXPECT_EQ(a.levels, b.levels);
  EXPECT_EQ(a.state_index, b.state_index);
  for (auto m : {&RewardTerms::r_theta, &RewardTerms::r_kappa, &RewardTerms::r_h, &RewardTerms::r_partner,
                 &RewardTerms::r_success, &RewardTerms::r_turn, &RewardTerms::r_lag}) {
    EXPECT_TRUE(same_bits(a.reward.*m, b.reward.*m)) << at << " reward";
  }
  expect_same(a.scan.sensor.position, b.scan.sensor.position, at + " sensor");
  EXPECT_TRUE(same_bits(a.scan.sensor.heading_rad, b.scan.sensor.heading_rad));
  EXPECT_TRUE(same_bits(a.scan.max_range_m, b.scan.max_range_m));
  EXPECT_TRUE(same_bits(a.scan.field_of_view_rad, b.scan.field_of_view_rad));
  ASSERT_EQ(a.scan.ranges_m.size(), b.scan.ranges_m.size());
  for (std::size_t i = 0; i < a.scan.ranges_m.size(); ++i) {
    EXPECT_TRUE(same_bits(a.scan.ranges_m[i], b.scan.ranges_m[i]))
        << at << " beam " << i << ": " << a.scan.ranges_m[i] << " vs " << b.scan.ranges_m[i];
  }
  EXPECT_EQ(a.scan.hit_kinds, b.scan.hit_kinds);
  ASSERT_EQ(a.collisions.size(), b.collisions.size());
  for (std::size_t i = 0; i < a.collisions.size(); ++i) {
    const CollisionEvent &ca = a.collisions[i], &cb = b.collisions[i];
    EXPECT_TRUE(same_bits(ca.time_s, cb.time_s));
    EXPECT_EQ(ca.a.kind, cb.a.kind);
    EXPECT_EQ(ca.a.index, cb.a.index);
    EXPECT_EQ(ca.b.kind, cb.b.kind);
    EXPECT_EQ(ca.b.index, cb.b.index);
    expect_same(ca.point, cb.point, at + " collision point");
  }
  ASSERT_EQ(a.people_forces.size(), b.people_forces.size()) << at;
  for (std::size_t i = 0; i < a.people_forces.size(); ++i)
    for (auto m : {&PersonForces::goal, &PersonForces::people, &PersonForces::robot, &PersonForces::anticipation,
                   &PersonForces::walls})
      expect_same(a.people_forces[i].*m, b.people_forces[i].*m, at + " person forces");
  ASSERT_EQ(a.hand.has_value(), b.hand.has_value()) << at;
  if (a.hand) {
    EXPECT_EQ(a.hand->agent, b.hand->agent) << at;
    EXPECT_EQ(a.hand->person, b.hand->person) << at;
    expect_same(a.hand->target_m, b.hand->target_m, at + " hand target");
    EXPECT_TRUE(same_bits(a.hand->time_constant_s, b.hand->time_constant_s)) << at;
    EXPECT_TRUE(same_bits(a.hand->max_speed_mps, b.hand->max_speed_mps)) << at;
  }
}

// A tripwire, not a property: these are the sizes (x86-64, GCC) of the structs the recording
// writes field by field. If one fails, a field was added or removed: record it in
// trajectory_io.cpp, compare it in expect_same above, document it in docs/RECORDING.md,
// then update the size here.
TEST(TrajectoryIo, RecordedStructsHaveTheFieldsTheWriterKnows) {
  EXPECT_EQ(sizeof(AgentState), 48u);
  EXPECT_EQ(sizeof(PartnerFeatures), 56u);
  EXPECT_EQ(sizeof(ForceBreakdown), 352u);  // 15 Vec2, 12 doubles, 3 bools, 16-byte aligned
  EXPECT_EQ(sizeof(SfgmParameters), 12 * 8u);
  EXPECT_EQ(sizeof(RewardTerms), 56u);
  EXPECT_EQ(sizeof(CollisionEvent), 48u);
  EXPECT_EQ(sizeof(LrfScan), 96u);
  EXPECT_EQ(sizeof(PersonForces), 5 * 16u);
  EXPECT_EQ(sizeof(Hand), 48u);
  // Frame::ahead (the situation ahead, 8 B and its padding) is derived for display and not
  // written, like people_forces (trajectory.hpp says so).
  EXPECT_EQ(sizeof(Frame), 1056u);
}

TEST(TrajectoryIo, RoundTripIsLosslessFieldByField) {
  const ScratchDir dir("roundtrip");
  const Trajectory original = synthetic_trajectory();
  const Scenario scenario = synthetic_scenario();
  write_trajectory(original, scenario, dir / "run.jsonl");
  const RecordedEpisode back = read_trajectory(dir / "run.jsonl");

  const Trajectory& t = back.trajectory;
  EXPECT_EQ(t.scenario_name, original.scenario_name);
  EXPECT_EQ(t.seed, original.seed);
  EXPECT_TRUE(same_bits(t.decision_period_s, original.decision_period_s));
  EXPECT_EQ(t.head_model, original.head_model);
  EXPECT_EQ(t.status, original.status);
  EXPECT_TRUE(same_bits(t.end_time_s, original.end_time_s));
  ASSERT_EQ(t.frames.size(), original.frames.size());
  for (std::size_t i = 0; i < t.frames.size(); ++i) expect_same(original.frames[i], t.frames[i]);
  EXPECT_EQ(trajectory_hash(t), trajectory_hash(original));

  EXPECT_EQ(scenario_to_json(back.scenario), scenario_to_json(scenario));  // every field of the scenario

  // Written again, the file is byte for byte the same.
  write_trajectory(t, back.scenario, dir / "again.jsonl");
  EXPECT_EQ(read_file(dir / "again.jsonl"), read_file(dir / "run.jsonl"));
}

TEST(TrajectoryIo, ARealEpisodeReadsBackWithTheSameHash) {
  Scenario scenario = synthetic_scenario();
  scenario.time_limit_s = 3.0;  // 30 decisions: enough frames, scans and forces to compare
  const Trajectory original = run_fixed_episode(scenario, 5, default_parameters());
  ASSERT_GE(original.frames.size(), 10u);
  ASSERT_FALSE(original.frames[3].scan.ranges_m.empty());
  const ScratchDir dir("episode");
  write_trajectory(original, scenario, dir / "episode.jsonl");
  const RecordedEpisode back = read_trajectory(dir / "episode.jsonl");
  ASSERT_EQ(back.trajectory.frames.size(), original.frames.size());
  for (std::size_t i = 0; i < original.frames.size(); ++i) expect_same(original.frames[i], back.trajectory.frames[i]);
  EXPECT_EQ(trajectory_hash(back.trajectory), trajectory_hash(original));
  EXPECT_EQ(back.trajectory.status, original.status);
}

TEST(TrajectoryIo, FileIsOneHeaderOneLinePerFrameAndAFooter) {
  const Trajectory t = synthetic_trajectory();
  const std::string text = trajectory_to_jsonl(t, synthetic_scenario());
  std::vector<nlohmann::json> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), t.frames.size() + 2);
  EXPECT_EQ(lines[0].at("format"), "sfgm-trajectory");
  EXPECT_EQ(lines[0].at("version"), 1);
  EXPECT_EQ(lines[0].at("seed").get<std::uint64_t>(), 0xfedcba9876543210ULL);
  EXPECT_EQ(lines[0].at("head_model"), "sigmoid_turn");
  EXPECT_EQ(lines[0].at("scenario").at("name"), "io_roundtrip");
  EXPECT_EQ(lines[2].at("index"), 1);
  EXPECT_EQ(lines[2].at("scan").at("ranges_m").size(), 683u);
  EXPECT_EQ(lines[2].at("scan").at("hit_kinds").get<std::string>().substr(0, 5), "01230");
  EXPECT_EQ(lines[2].at("collisions").at(0).at("b").at("kind"), "obstacle");
  EXPECT_EQ(lines[1].at("forces").at("d_R_h"), "inf");
  EXPECT_EQ(lines.back().at("end").at("status"), "partner_lost");
  EXPECT_EQ(lines.back().at("end").at("frames"), 4);
  // Float ranges are written short: 0.1f as 0.1, not 0.10000000149011612.
  EXPECT_NE(lines[1].dump().find("\"ranges_m\":[0.1,5.6,"), std::string::npos);
}

TEST(TrajectoryIo, EveryDoubleAndFloatSurvivesTheText) {
  // nlohmann writes doubles with round-trip precision; check it on a million bit patterns
  // is too slow for a unit test, so 20,000 random ones plus the awkward specials.
  Awkward a(7);
  for (int i = 0; i < 20000; ++i) {
    const double d = a.next();
    const double back = nlohmann::json::parse(nlohmann::json(d).dump()).get<double>();
    ASSERT_TRUE(same_bits(d, back)) << nlohmann::json(d).dump();
  }
  // Whole frames of random ranges (also through the short-form encoding).
  Trajectory t = synthetic_trajectory();
  for (Frame& f : t.frames) {
    for (float& r : f.scan.ranges_m) r = a.range();
  }
  const RecordedEpisode back = parse_trajectory(trajectory_to_jsonl(t, synthetic_scenario()), "memory");
  for (std::size_t i = 0; i < t.frames.size(); ++i) {
    for (std::size_t k = 0; k < t.frames[i].scan.ranges_m.size(); ++k) {
      ASSERT_TRUE(same_bits(t.frames[i].scan.ranges_m[k], back.trajectory.frames[i].scan.ranges_m[k]));
    }
  }
}

// The recording's text with line `n` (1-based) replaced through `edit`.
std::string edit_line(const std::string& text, int n, const std::function<std::string(std::string)>& edit) {
  std::istringstream in(text);
  std::string out;
  int i = 0;
  for (std::string line; std::getline(in, line);) {
    ++i;
    out += (i == n ? edit(line) : line) + "\n";
  }
  return out;
}

// Expects the text to be refused at `line` with a message containing `what`.
void expect_refused(const std::string& text, int line, const std::string& what) {
  const ScratchDir dir("refused");
  const fs::path file = dir / "bad.jsonl";
  write_file_atomically(file, text);
  try {
    read_trajectory(file);
    ADD_FAILURE() << "accepted a file that should fail at line " << line << " with: " << what;
  } catch (const FileError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.file(), file.string());
    EXPECT_NE(std::string(e.what()).find(file.string() + ": line " + std::to_string(line) + ", column "),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

std::string good_text() { return trajectory_to_jsonl(synthetic_trajectory(), synthetic_scenario()); }

TEST(TrajectoryIo, TruncatedFilesAreRefusedWithTheLineNumber) {
  const std::string text = good_text();
  // Cut in the middle of line 3 (the second frame).
  std::size_t line3 = 0;
  for (int i = 0; i < 2; ++i) line3 = text.find('\n', line3) + 1;
  expect_refused(text.substr(0, line3 + 500), 3, "not valid JSON");
  // Cut cleanly after the last frame: the footer is missing.
  const std::size_t footer = text.rfind('\n', text.size() - 2) + 1;
  expect_refused(text.substr(0, footer), 6, "file ends before the footer");
  // A frame line lost: the footer's count disagrees.
  expect_refused(edit_line(text, 3, [](std::string) { return std::string(); }), 3, "empty line");
  std::string dropped;
  {
    std::istringstream in(text);
    int i = 0;
    for (std::string line; std::getline(in, line);) {
      if (++i != 4) dropped += line + "\n";
    }
  }
  expect_refused(dropped, 5, "footer counts 4 frames but the file holds 3");
  expect_refused("", 1, "empty file");
}

TEST(TrajectoryIo, CorruptedFieldsAreRefusedWithLineAndPointer) {
  const std::string text = good_text();
  auto replace = [](const std::string& from, const std::string& to) {
    return [from, to](std::string line) {
      const auto at = line.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      return line.replace(at, from.size(), to);
    };
  };
  expect_refused(edit_line(text, 1, replace("\"sfgm-trajectory\"", "\"sfgm-scenario\"")), 1,
                 "/format: expected \"sfgm-trajectory\"");
  // The header's own "version" is its last key (keys are sorted; the scenario has one too).
  auto replace_last = [](const std::string& from, const std::string& to) {
    return [from, to](std::string line) { return line.replace(line.rfind(from), from.size(), to); };
  };
  expect_refused(edit_line(text, 1, replace_last("\"version\":1", "\"version\":2")), 1,
                 "/version: unsupported version 2");
  expect_refused(edit_line(text, 1, replace("\"sigmoid_turn\"", "\"wobble\"")), 1, "unknown head_model \"wobble\"");
  expect_refused(edit_line(text, 3, replace("\"heading_rad\":", "\"heading_rad\":\"north\",\"x\":")), 3,
                 "/partner/heading_rad: expected a number");
  expect_refused(edit_line(text, 2, replace("\"state_index\":", "\"mystery\":1,\"state_index\":")), 2,
                 "/mystery: unknown key \"mystery\"");
  expect_refused(edit_line(text, 4, replace("\"hit_kinds\":\"0123", "\"hit_kinds\":\"0129")), 4,
                 "/scan/hit_kinds: character 3 is '9'");
  expect_refused(edit_line(text, 4, replace("\"hit_kinds\":\"0123", "\"hit_kinds\":\"012")), 4,
                 "682 hit kinds for 683 ranges");
  expect_refused(edit_line(text, 3, replace("\"kind\":\"obstacle\"", "\"kind\":\"tree\"")), 3,
                 "/collisions/0/b/kind: unknown kind \"tree\"");
  expect_refused(edit_line(text, 2, replace("\"levels\":[", "\"levels\":[1,")), 2,
                 "/levels: expected an array of 12, got an array of 13");
  expect_refused(edit_line(text, 6, replace("\"partner_lost\"", "\"lost\"")), 6, "/end/status: unknown status");
  expect_refused(text + "{\"index\":9}\n", 7, "content after the footer");
}

TEST(TrajectoryIo, UnreadableFileNamesTheFile) {
  const ScratchDir dir("missing");
  try {
    read_trajectory(dir / "nope.jsonl");
    ADD_FAILURE() << "read a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nope.jsonl"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sfgm
