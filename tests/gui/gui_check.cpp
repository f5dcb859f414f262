// Checks for the studio's screenshots and --info files (tests/gui/CMakeLists.txt):
//   gui_check screenshot SHOT.png INFO.json          size, background, robot and LRF colours
//   gui_check differ ON.png OFF.png INFO.json        a layer toggle changed the pixels near the robot
//   gui_check record SCENARIO.json OUT.jsonl SEED    writes a recording with write_trajectory
//   gui_check replay SHOT.png INFO.json REC.jsonl K  the frame shown is frame K of the recording
//   gui_check training INFO.json N                   a training of N episodes filled the plots
//   gui_check same_frame A.json B.json K             both show live frame K of K+1, robot alike
//   gui_check probe SHOT.png INFO.json NAME R MIN [absent]
//                                                    at least MIN pixels of the probe's colour
//                                                    (blended over the background by its alpha)
//                                                    within R px of /probes/NAME/px; "absent":
//                                                    fewer than MIN
//   gui_check clear INFO.json                        the scenario's bounds lie inside the viewport
//                                                    and clear of the legend strip
//   gui_check plot_series SHOT.png INFO.json TITLE MIN
//                                                    each curve of the plot TITLE (its /series):
//                                                    at least MIN pixels of its colour in the
//                                                    plot's area and some in its legend entry
//   gui_check ghost_is_trial INFO.json G SCENARIO.json TRAINING_SEED EPISODE
//                                                    the ghosts run the trial of training episode
//                                                    EPISODE (0-based) of a training seeded
//                                                    TRAINING_SEED (/ghost_trial/seed is
//                                                    mix_seed(seed, episode, 0)), and ghost G is
//                                                    that trial at the mid levels: its frames and
//                                                    its robot at /ghosts/G/frame_index as
//                                                    run_fixed_episode's
//   gui_check gif FILE.gif INFO.json                 the GIF's first frame keeps the background
//                                                    colour (most pixels within 3 of it)
//   gui_check gif_colour FILE.gif R G B TOL MIN [absent]
//                                                    the GIF's last frame has at least MIN pixels
//                                                    within TOL of (R, G, B) (0-255); "absent":
//                                                    fewer than MIN
//   gui_check timeline INFO.json                     the timeline is sane: the frame shown is the
//                                                    cursor's, and the last of frame_count
//   gui_check ghost_is_live A.json G B.json          ghost G of A is at B's live frame, pose alike
//   gui_check ghost_drawn SHOT.png INFO.json G drawn|absent
//                                                    ghost G's robot outline colour (its colour at
//                                                    0.85 over the background, within 40) has at
//                                                    least 20 pixels within its footprint, or fewer
//   gui_check ghost_world INFO.json G                prints ghost G's robot position "X Y" (m), for a
//                                                    script that moves the mouse there
//   gui_check headers_whole INFO.json N              Compare drew N column headers, each whole: a
//                                                    name wider than its cell took as many lines
//                                                    as its width needs (wrapped, not cut)
//   gui_check labels_apart INFO.json MIN [KIND...]   at least MIN viewport labels, no two overlapping,
//                                                    among them one of each KIND (zone, force, ...)
//   gui_check labels_clear INFO.json                 no viewport label covers an agent's disc (robot,
//                                                    partner, people, from /robot_px, /partner_m,
//                                                    /people_m, /camera, /agent_radii_m) or crosses
//                                                    a force arrow (/arrow_segments_px)
//   gui_check world_pixel SHOT.png INFO.json X Y background|drawn
//                                                    the 5x5 pixels at world point (X, Y) m are all
//                                                    the background's colour (within 6), or not all
//   gui_check info INFO.json CHECK...                 each CHECK on the --info file:
//       /pointer=VALUE    equal (VALUE as JSON: 5, true, "text")
//       /pointer~TEXT     the string there contains TEXT (an array: one of its strings does)
//       /pointer!~TEXT    it does not
//       /pointer=@/other  equal to the value at /other in the same file
//       /pointer!=VALUE   not equal
//       /pointer>NUMBER   greater;  /pointer<NUMBER  less (NUMBER may be @/other)
//       help:KEY=TEXT     the F1 help lists KEY with a line containing TEXT
//       nohelp:KEY=TEXT   it does not
#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/base/seed.hpp"
#include "core/io/scenario_io.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/model/parameters.hpp"
#include "core/sim/episode.hpp"

namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const {
    return &rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3];
  }
};

int failures = 0;

void expect(bool ok, const std::string& what) {
  std::cout << (ok ? "ok   " : "FAIL ") << what << "\n";
  if (!ok) ++failures;
}

Image load_png(const std::string& path) {
  Image image;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 3);
  if (data == nullptr) {
    std::cerr << "cannot read " << path << "\n";
    std::exit(2);
  }
  image.rgb.assign(data, data + static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3);
  stbi_image_free(data);
  return image;
}

nlohmann::json load_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << "cannot read " << path << "\n";
    std::exit(2);
  }
  return nlohmann::json::parse(in);
}

std::array<int, 3> rgb_of(const nlohmann::json& color) {
  return {static_cast<int>(std::lround(color[0].get<double>() * 255)),
          static_cast<int>(std::lround(color[1].get<double>() * 255)),
          static_cast<int>(std::lround(color[2].get<double>() * 255))};
}

bool near(const unsigned char* p, const std::array<int, 3>& c, int tolerance) {
  return std::abs(p[0] - c[0]) <= tolerance && std::abs(p[1] - c[1]) <= tolerance && std::abs(p[2] - c[2]) <= tolerance;
}

// Pixels within `radius` of (cx, cy) for which `pred` holds.
template <class Pred>
int count_around(const Image& image, double cx, double cy, int radius, Pred pred) {
  int n = 0;
  for (int y = static_cast<int>(cy) - radius; y <= static_cast<int>(cy) + radius; ++y)
    for (int x = static_cast<int>(cx) - radius; x <= static_cast<int>(cx) + radius; ++x) {
      if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
      if ((x - cx) * (x - cx) + (y - cy) * (y - cy) > radius * radius) continue;
      if (pred(image.at(x, y))) ++n;
    }
  return n;
}

// The LRF rays: red dominant over the dark background.
bool lrf_like(const unsigned char* p) { return p[0] > p[1] + 25 && p[0] > p[2] + 20 && p[1] < 120; }

int check_screenshot(const std::string& png, const std::string& info_path) {
  const Image image = load_png(png);
  const nlohmann::json info = load_json(info_path);
  expect(image.width == 1280 && image.height == 720,
         "screenshot is 1280x720 (" + std::to_string(image.width) + "x" + std::to_string(image.height) + ")");
  const auto bg = rgb_of(info["palette"]["background"]);
  const auto& vp = info["camera"]["viewport"];
  const int x0 = vp[0].get<int>(), y0 = vp[1].get<int>(), w = vp[2].get<int>(), h = vp[3].get<int>();
  int background = 0, total = 0;
  for (int y = y0; y < y0 + h; y += 3)
    for (int x = x0; x < x0 + w; x += 3, ++total)
      if (near(image.at(x, y), bg, 3)) ++background;
  expect(background > total / 3, "the viewport is mostly the background colour (" + std::to_string(background) +
                                     " of " + std::to_string(total) + ")");
  const double rx = info["robot_px"][0].get<double>(), ry = info["robot_px"][1].get<double>();
  expect(rx >= x0 && rx < x0 + w && ry >= y0 && ry < y0 + h, "the robot is inside the viewport");
  const auto robot = rgb_of(info["palette"]["robot"]);
  const int robot_pixels = count_around(image, rx, ry, 10, [&](const unsigned char* p) { return near(p, robot, 12); });
  expect(robot_pixels >= 10, "robot colour at the robot (" + std::to_string(robot_pixels) + " px)");
  if (info["layers"]["lrf"].get<bool>()) {
    const int lrf_pixels = count_around(image, rx, ry, 50, lrf_like);
    expect(lrf_pixels >= 50, "LRF colour around the robot (" + std::to_string(lrf_pixels) + " px)");
  }
  return failures == 0 ? 0 : 1;
}

int check_differ(const std::string& on_png, const std::string& off_png, const std::string& info_path) {
  const Image on = load_png(on_png), off = load_png(off_png);
  const nlohmann::json info = load_json(info_path);
  const double rx = info["robot_px"][0].get<double>(), ry = info["robot_px"][1].get<double>();
  expect(on.width == off.width && on.height == off.height, "both screenshots have the same size");
  int changed = 0;
  for (int y = static_cast<int>(ry) - 60; y <= static_cast<int>(ry) + 60; ++y)
    for (int x = static_cast<int>(rx) - 60; x <= static_cast<int>(rx) + 60; ++x) {
      if (x < 0 || y < 0 || x >= on.width || y >= on.height) continue;
      const unsigned char *a = on.at(x, y), *b = off.at(x, y);
      if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 24) ++changed;
    }
  expect(changed > 200, "turning the LRF layer off changed pixels near the robot (" + std::to_string(changed) + ")");
  const int red_on = count_around(on, rx, ry, 50, lrf_like), red_off = count_around(off, rx, ry, 50, lrf_like);
  expect(red_on > red_off + 100, "the LRF colour is there with the layer and gone without it (" +
                                     std::to_string(red_on) + " vs " + std::to_string(red_off) + ")");
  return failures == 0 ? 0 : 1;
}

int make_recording(const std::string& scenario_path, const std::string& out, std::uint64_t seed) {
  const sfgm::Scenario scenario = sfgm::load_scenario(scenario_path);
  const sfgm::Trajectory t = sfgm::run_fixed_episode(scenario, seed, sfgm::default_parameters());
  sfgm::write_trajectory(t, scenario, out);
  std::cout << "recorded " << t.frames.size() << " frames of " << scenario.name << "\n";
  return t.frames.size() > 30 ? 0 : 1;
}

int check_replay(const std::string& png, const std::string& info_path, const std::string& recording, std::size_t k) {
  const Image image = load_png(png);
  const nlohmann::json info = load_json(info_path);
  const sfgm::RecordedEpisode rec = sfgm::read_trajectory(recording);
  if (k >= rec.trajectory.frames.size()) {
    std::cerr << "recording has only " << rec.trajectory.frames.size() << " frames\n";
    return 2;
  }
  const sfgm::Frame& f = rec.trajectory.frames[k];
  expect(info["source"] == "episode", "the studio shows a recorded episode");
  expect(info["frame_index"].get<int>() == f.index, "frame shown is " + std::to_string(f.index) + " (studio: " +
                                                        std::to_string(info["frame_index"].get<int>()) + ")");
  expect(std::abs(info["time_s"].get<double>() - f.time_s) < 1e-9, "time shown is the frame's time");
  // Where frame K's robot must be on screen, from the camera the studio reports.
  const auto& cam = info["camera"];
  const auto& vp = cam["viewport"];
  const double ppm = cam["pixels_per_m"].get<double>();
  const double px =
      vp[0].get<double>() + 0.5 * vp[2].get<double>() + (f.robot.position.x() - cam["center"][0].get<double>()) * ppm;
  const double py =
      vp[1].get<double>() + 0.5 * vp[3].get<double>() - (f.robot.position.y() - cam["center"][1].get<double>()) * ppm;
  const auto robot = rgb_of(info["palette"]["robot"]);
  const int at_k = count_around(image, px, py, 6, [&](const unsigned char* p) { return near(p, robot, 12); });
  expect(at_k >= 6, "robot colour where frame K puts the robot (" + std::to_string(at_k) + " px)");
  // And not where frame 0 put it, when the robot has moved since.
  const sfgm::Frame& f0 = rec.trajectory.frames.front();
  if ((f0.robot.position - f.robot.position).norm() * ppm > 30.0) {
    const double qx = px + (f0.robot.position.x() - f.robot.position.x()) * ppm;
    const double qy = py - (f0.robot.position.y() - f.robot.position.y()) * ppm;
    const int at_0 = count_around(image, qx, qy, 4, [&](const unsigned char* p) { return near(p, robot, 12); });
    expect(at_0 < 10, "no robot body where frame 0 had it (" + std::to_string(at_0) + " px)");
  }
  return failures == 0 ? 0 : 1;
}

int check_training(const std::string& info_path, std::size_t n) {
  const nlohmann::json info = load_json(info_path);
  const auto& t = info["training"];
  expect(t["episodes_plotted"].get<std::size_t>() == n, "the plots hold " + std::to_string(n) + " episodes (" +
                                                            std::to_string(t["episodes_plotted"].get<std::size_t>()) +
                                                            ")");
  expect(t["returns"].size() == n && t["steps"].size() == n && t["epsilon"].size() == n,
         "every plot has one point per episode");
  bool steps_positive = true, epsilon_decays = !t["epsilon"].empty();
  for (std::size_t i = 0; i < t["steps"].size(); ++i)
    steps_positive = steps_positive && t["steps"][i].get<double>() >= 1.0;
  // The training panel's defaults: epsilon 0.6 (Table II), decaying by 0.99 per episode (the
  // studio's shorter schedule; `sfgm train` uses 0.998): 0.6, 0.594, 0.58806.
  for (std::size_t i = 0; i < t["epsilon"].size(); ++i)
    epsilon_decays =
        epsilon_decays && std::abs(t["epsilon"][i].get<double>() - 0.6 * std::pow(0.99, static_cast<double>(i))) < 1e-6;
  expect(steps_positive, "every episode took at least one decision");
  expect(epsilon_decays, "episode e explores with epsilon 0.6 x 0.99^e (" + t["epsilon"].dump() + ")");
  return failures == 0 ? 0 : 1;
}

int check_same_frame(const std::string& a_path, const std::string& b_path, std::size_t k) {
  const nlohmann::json a = load_json(a_path), b = load_json(b_path);
  for (const nlohmann::json* j : {&a, &b}) {
    expect((*j)["source"] == "live", "the live episode is shown");
    expect((*j)["cursor"].get<std::size_t>() == k,
           "the cursor is at frame " + std::to_string(k) + " (" + (*j)["cursor"].dump() + ")");
    expect((*j)["frame_count"].get<std::size_t>() == k + 1,
           "k recorded frames and the preview (" + (*j)["frame_count"].dump() + " frames)");
  }
  // The same seed and the same choices: bit-identical poses, printed exactly by the JSON.
  expect(a["robot"] == b["robot"],
         "the branched episode is the straight one: " + a["robot"].dump() + " vs " + b["robot"].dump());
  expect(a["time_s"] == b["time_s"], "at the same time");
  return failures == 0 ? 0 : 1;
}

int check_probe(const std::string& png, const std::string& info_path, const std::string& name, int radius,
                int min_pixels, bool absent) {
  const Image image = load_png(png);
  const nlohmann::json info = load_json(info_path);
  if (!info["probes"].contains(name)) {
    expect(false, "the studio reports the probe " + name);
    return 1;
  }
  const auto& probe = info["probes"][name];
  const auto bg = rgb_of(info["palette"]["background"]);
  const auto c = rgb_of(probe["color"]);
  const double a = probe["color"][3].get<double>();
  std::array<int, 3> want{};
  for (int k = 0; k < 3; ++k)
    want[static_cast<std::size_t>(k)] =
        static_cast<int>(std::lround(a * c[static_cast<std::size_t>(k)] + (1.0 - a) * bg[static_cast<std::size_t>(k)]));
  const double x = probe["px"][0].get<double>(), y = probe["px"][1].get<double>();
  const int n = count_around(image, x, y, radius, [&](const unsigned char* p) { return near(p, want, 14); });
  const std::string what = name + " colour within " + std::to_string(radius) + " px of (" + std::to_string(int(x)) +
                           ", " + std::to_string(int(y)) + "): " + std::to_string(n) + " px";
  expect(absent ? n < min_pixels : n >= min_pixels, what + (absent ? " < " : " >= ") + std::to_string(min_pixels));
  return failures == 0 ? 0 : 1;
}

int check_clear(const std::string& info_path) {
  const nlohmann::json info = load_json(info_path);
  const auto& b = info["bounds_px"];
  const auto& vp = info["camera"]["viewport"];
  const double vx0 = vp[0].get<double>(), vy0 = vp[1].get<double>();
  const double vx1 = vx0 + vp[2].get<double>(), vy1 = vy0 + vp[3].get<double>();
  expect(b[0].get<double>() >= vx0 - 0.5 && b[2].get<double>() <= vx1 + 0.5 && b[1].get<double>() >= vy0 - 0.5 &&
             b[3].get<double>() <= vy1 + 0.5,
         "the scenario's bounds " + b.dump() + " lie inside the viewport " + vp.dump());
  if (!info.contains("legend_px") || info["legend_px"].is_null()) {
    expect(false, "the studio reports where its legend is");
    return 1;
  }
  const auto& l = info["legend_px"];
  const bool overlap = b[0].get<double>() < l[2].get<double>() && l[0].get<double>() < b[2].get<double>() &&
                       b[1].get<double>() < l[3].get<double>() && l[1].get<double>() < b[3].get<double>();
  expect(!overlap, "the legend " + l.dump() + " does not cover the scenario " + b.dump());
  return failures == 0 ? 0 : 1;
}

int check_gif(const std::string& gif, const std::string& info_path) {
  const Image image = load_png(gif);  // stb reads a GIF's first frame too
  const nlohmann::json info = load_json(info_path);
  const auto bg = rgb_of(info["palette"]["background"]);
  int background = 0, total = 0;
  for (int y = 0; y < image.height; y += 3)
    for (int x = 0; x < image.width; x += 3, ++total)
      if (near(image.at(x, y), bg, 3)) ++background;
  expect(background > total / 3, "the GIF's background is the studio's (" + std::to_string(background) + " of " +
                                     std::to_string(total) + " samples within 3)");
  return failures == 0 ? 0 : 1;
}

int check_gif_colour(const std::string& gif, const std::array<int, 3>& colour, int tolerance, int min_pixels,
                     bool absent) {
  std::ifstream in(gif, std::ios::binary | std::ios::ate);
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg())), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  int* delays = nullptr;
  int width = 0, height = 0, frames = 0, channels = 0;
  unsigned char* data =
      stbi_load_gif_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()), &delays,
                                &width, &height, &frames, &channels, 4);
  if (data == nullptr || frames < 1) {
    std::cerr << "cannot read the frames of " << gif << "\n";
    return 2;
  }
  const std::size_t frame_bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
  const unsigned char* last = data + frame_bytes * static_cast<std::size_t>(frames - 1);
  int n = 0;
  for (std::size_t i = 0; i < frame_bytes; i += 4)
    if (near(last + i, colour, tolerance)) ++n;
  stbi_image_free(data);
  stbi_image_free(delays);
  const std::string what = "pixels of (" + std::to_string(colour[0]) + ", " + std::to_string(colour[1]) + ", " +
                           std::to_string(colour[2]) + ") in the last of " + std::to_string(frames) +
                           " frames: " + std::to_string(n);
  expect(absent ? n < min_pixels : n >= min_pixels, what + (absent ? " < " : " >= ") + std::to_string(min_pixels));
  return failures == 0 ? 0 : 1;
}

int check_timeline(const std::string& info_path) {
  const nlohmann::json info = load_json(info_path);
  const auto cursor = info["cursor"].get<std::size_t>(), count = info["frame_count"].get<std::size_t>();
  expect(count >= 1 && cursor + 1 == count,
         "frame " + std::to_string(cursor) + " of " + std::to_string(count) + ": the head of the watched episode");
  expect(info["frame_index"].get<std::size_t>() == cursor, "the frame shown is the cursor's");
  return failures == 0 ? 0 : 1;
}

bool help_lists(const nlohmann::json& info, const std::string& key, const std::string& text) {
  for (const auto& row : info.value("help_rows", nlohmann::json::array()))
    if (row.at(0).get<std::string>() == key && row.at(1).get<std::string>().find(text) != std::string::npos)
      return true;
  return false;
}

int check_info(const std::string& path, const std::vector<std::string>& checks) {
  const nlohmann::json info = load_json(path);
  for (const std::string& c : checks) {
    if (c.rfind("help:", 0) == 0 || c.rfind("nohelp:", 0) == 0) {
      const bool want = c[0] == 'h';
      const std::string rest = c.substr(want ? 5 : 7);
      const std::size_t eq = rest.find('=');
      const bool has = help_lists(info, rest.substr(0, eq), eq == std::string::npos ? "" : rest.substr(eq + 1));
      expect(has == want,
             c + " (help has " + std::to_string(info.value("help_rows", nlohmann::json::array()).size()) + " rows)");
      continue;
    }
    const std::size_t op = c.find_first_of("=~!<>");
    if (op == std::string::npos) throw std::runtime_error("cannot read the check " + c);
    const nlohmann::json::json_pointer pointer(c.substr(0, op));
    const bool negate = c[op] == '!';
    const char kind = negate ? (op + 1 < c.size() && c[op + 1] == '~' ? '~' : '=') : c[op];
    const std::string value = c.substr(op + (negate ? 2 : 1));
    if (!info.contains(pointer)) {
      expect(false, c + ": " + c.substr(0, op) + " is not in " + path);
      continue;
    }
    const nlohmann::json& got = info.at(pointer);
    bool ok = false;
    if (kind == '=') {
      // "=@/other/pointer" compares with another value of the same file.
      const bool other = !value.empty() && value[0] == '@';
      if (other && !info.contains(nlohmann::json::json_pointer(value.substr(1)))) {
        expect(false, c + ": " + value.substr(1) + " is not in " + path);
        continue;
      }
      const nlohmann::json want =
          other ? info.at(nlohmann::json::json_pointer(value.substr(1))) : nlohmann::json::parse(value);
      ok = want.is_number() && got.is_number() ? std::abs(want.get<double>() - got.get<double>()) < 1e-9 : want == got;
      if (negate) ok = !ok;
    } else if (kind == '~') {
      ok = got.is_string() && got.get<std::string>().find(value) != std::string::npos;
      if (got.is_array())  // an array: one of its strings contains TEXT
        ok = std::any_of(got.begin(), got.end(), [&value](const nlohmann::json& e) {
          return e.is_string() && e.get<std::string>().find(value) != std::string::npos;
        });
      if (negate) ok = !ok;
    } else {
      // ">@/other" and "<@/other" compare with another number of the same file.
      const double bound = !value.empty() && value[0] == '@'
                               ? info.at(nlohmann::json::json_pointer(value.substr(1))).get<double>()
                               : std::stod(value);
      ok = got.is_number() && (kind == '>' ? got.get<double>() > bound : got.get<double>() < bound);
    }
    expect(ok, c + " (is " + got.dump() + ")");
  }
  return failures == 0 ? 0 : 1;
}

// Ghost `g` of `a` shows the very frame that `b` (the same trial, driven live by the ghost's
// source) shows: same index, same robot pose.
int check_ghost_is_live(const std::string& a_path, std::size_t g, const std::string& b_path) {
  const nlohmann::json a = load_json(a_path), b = load_json(b_path);
  if (!a.contains("ghosts") || a["ghosts"].size() <= g) {
    std::cerr << a_path << " has no ghost " << g << "\n";
    return 1;
  }
  const auto& ghost = a["ghosts"][g];
  expect(ghost["frame_index"] == b["frame_index"],
         "the ghost shows frame " + b["frame_index"].dump() + " (is " + ghost["frame_index"].dump() + ")");
  const double dx = ghost["robot"][0].get<double>() - b["robot"]["x"].get<double>();
  const double dy = ghost["robot"][1].get<double>() - b["robot"]["y"].get<double>();
  const double dh = ghost["robot"][2].get<double>() - b["robot"]["heading_rad"].get<double>();
  expect(std::abs(dx) + std::abs(dy) + std::abs(dh) < 1e-9,
         "the ghost's robot is where the live run of its source puts it (off by " + std::to_string(dx) + ", " +
             std::to_string(dy) + ", " + std::to_string(dh) + ")");
  return failures == 0 ? 0 : 1;
}

// The viewport's labels (/label_boxes of --info): at least `min_count` of them, no two overlapping,
// and a label of each of `kinds` (/label_kinds) among them.
int check_labels_apart(const std::string& info_path, std::size_t min_count, const std::vector<std::string>& kinds) {
  const nlohmann::json info = load_json(info_path);
  const nlohmann::json& boxes = info.at("label_boxes");
  expect(boxes.size() >= min_count,
         std::to_string(boxes.size()) + " labels drawn, at least " + std::to_string(min_count) + " expected");
  const nlohmann::json& drawn_kinds = info.at("label_kinds");
  for (const std::string& kind : kinds) {
    const auto n = std::count(drawn_kinds.begin(), drawn_kinds.end(), kind);
    expect(n > 0, std::to_string(n) + " " + kind + " label(s) among them");
  }
  auto overlap = [](const nlohmann::json& a, const nlohmann::json& b) {
    return a[0].get<double>() < b[2].get<double>() && b[0].get<double>() < a[2].get<double>() &&
           a[1].get<double>() < b[3].get<double>() && b[1].get<double>() < a[3].get<double>();
  };
  std::string overlapping;
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      if (overlap(boxes[i], boxes[j])) overlapping += " " + std::to_string(i) + "/" + std::to_string(j);
  expect(overlapping.empty(), "no two labels overlap (overlapping pairs:" + overlapping + ")");
  return failures == 0 ? 0 : 1;
}

int check_world_pixel(const std::string& png, const std::string& info_path, double x, double y, bool background) {
  const Image image = load_png(png);
  const nlohmann::json info = load_json(info_path);
  const nlohmann::json& cam = info.at("camera");
  const double ppm = cam.at("pixels_per_m").get<double>();
  const int px =
      static_cast<int>(std::lround(cam["viewport"][0].get<double>() + 0.5 * cam["viewport"][2].get<double>() +
                                   (x - cam["center"][0].get<double>()) * ppm));
  const int py =
      static_cast<int>(std::lround(cam["viewport"][1].get<double>() + 0.5 * cam["viewport"][3].get<double>() -
                                   (y - cam["center"][1].get<double>()) * ppm));
  if (px < 0 || py < 0 || px >= image.width || py >= image.height) throw std::runtime_error("point off the screenshot");
  // The 5x5 pixels round it (a 1-px line is drawn within a pixel or two of the exact point).
  const nlohmann::json& bg = info.at("palette").at("background");
  int drawn = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const unsigned char* p =
          image.at(std::clamp(px + dx, 0, image.width - 1), std::clamp(py + dy, 0, image.height - 1));
      bool is_background = true;
      for (int k = 0; k < 3; ++k)
        is_background = is_background && std::abs(static_cast<int>(p[k]) -
                                                  static_cast<int>(std::lround(bg[k].get<double>() * 255.0))) <= 6;
      drawn += is_background ? 0 : 1;
    }
  expect(background ? drawn == 0 : drawn > 0, "round (" + std::to_string(x) + ", " + std::to_string(y) + ") m " +
                                                  std::to_string(drawn) + " of 25 pixels differ from the background");
  return failures == 0 ? 0 : 1;
}

int check_ghost_drawn(const std::string& png, const std::string& info_path, std::size_t g, bool drawn) {
  const Image image = load_png(png);
  const nlohmann::json info = load_json(info_path);
  const nlohmann::json& cam = info.at("camera");
  const nlohmann::json& ghost = info.at("ghosts").at(g);
  const double ppm = cam.at("pixels_per_m").get<double>();
  const double px = cam["viewport"][0].get<double>() + 0.5 * cam["viewport"][2].get<double>() +
                    (ghost["robot"][0].get<double>() - cam["center"][0].get<double>()) * ppm;
  const double py = cam["viewport"][1].get<double>() + 0.5 * cam["viewport"][3].get<double>() -
                    (ghost["robot"][1].get<double>() - cam["center"][1].get<double>()) * ppm;
  const nlohmann::json& bg = info.at("palette").at("background");
  std::array<int, 3> outline{};
  for (int k = 0; k < 3; ++k)
    outline[static_cast<std::size_t>(k)] =
        static_cast<int>(std::lround((0.85 * ghost["colour"][k].get<double>() + 0.15 * bg[k].get<double>()) * 255.0));
  const int n = count_around(image, px, py, static_cast<int>(std::ceil(0.3 * ppm)) + 2,
                             [&](const unsigned char* p) { return near(p, outline, 40); });
  expect(drawn ? n >= 20 : n < 20, "ghost " + ghost["source"].get<std::string>() + ": " + std::to_string(n) +
                                       " pixels of its outline colour round its robot (" +
                                       (drawn ? "drawn" : "absent") + " expected)");
  return failures == 0 ? 0 : 1;
}

// Pixels of `colour` (within 30 a channel) in the box x0, y0, x1, y1 grown by `margin`.
int count_in_box(const Image& image, const nlohmann::json& box, int margin, const std::array<int, 3>& colour) {
  int n = 0;
  for (int y = static_cast<int>(box[1].get<double>()) - margin; y <= static_cast<int>(box[3].get<double>()) + margin;
       ++y)
    for (int x = static_cast<int>(box[0].get<double>()); x <= static_cast<int>(box[2].get<double>()); ++x)
      if (x >= 0 && y >= 0 && x < image.width && y < image.height && near(image.at(x, y), colour, 30)) ++n;
  return n;
}

int check_plot_series(const std::string& png, const std::string& info_path, const std::string& title, int min) {
  const Image image = load_png(png);
  const nlohmann::json info = load_json(info_path);
  const nlohmann::json& plot = info.at("plots").at(title);
  expect(plot.contains("series") && !plot["series"].empty(), title + " has curves");
  if (failures > 0) return 1;
  for (const nlohmann::json& s : plot["series"]) {
    const std::array<int, 3> colour = rgb_of(s.at("colour"));
    const std::string label = s.at("label").get<std::string>();
    // A curve at 0 or 1 may lie over the border: a few pixels above and below the area count.
    const int curve = count_in_box(image, plot.at("area_px"), 8, colour);
    const int legend = count_in_box(image, s.at("legend_px"), 0, colour);
    expect(curve >= min, title + " " + label + ": " + std::to_string(curve) + " pixels of its colour in the plot");
    expect(legend >= 10, title + " " + label + ": " + std::to_string(legend) + " pixels of its colour in its legend");
  }
  return failures == 0 ? 0 : 1;
}

int check_ghost_is_trial(const std::string& info_path, std::size_t g, const std::string& scenario_path,
                         std::uint64_t training_seed, std::uint64_t episode) {
  const nlohmann::json info = load_json(info_path);
  const nlohmann::json& trial = info.at("ghost_trial");
  expect(trial.is_object(), "the ghosts run a kept training episode's trial");
  if (failures > 0) return 1;
  const std::uint64_t seed = trial.at("seed").get<std::uint64_t>();
  expect(seed == sfgm::mix_seed(training_seed, episode, 0),
         "its seed " + std::to_string(seed) + " is that of training episode " + std::to_string(episode));
  const sfgm::Trajectory t =
      sfgm::run_fixed_episode(sfgm::load_scenario(scenario_path), seed, sfgm::default_parameters());
  const nlohmann::json& ghost = info.at("ghosts").at(g);
  expect(ghost.at("frames").get<std::size_t>() == t.frames.size(),
         "ghost " + std::to_string(g) + ": " + ghost.at("frames").dump() + " frames, the mid-level run " +
             std::to_string(t.frames.size()));
  const std::size_t k = ghost.at("frame_index").get<std::size_t>();
  if (k >= t.frames.size()) return 1;
  const sfgm::AgentState& robot = t.frames[k].robot;
  const nlohmann::json& at = ghost.at("robot");
  expect(std::abs(at[0].get<double>() - robot.position.x()) < 1e-5 &&
             std::abs(at[1].get<double>() - robot.position.y()) < 1e-5 &&
             std::abs(at[2].get<double>() - robot.heading_rad) < 1e-5,
         "its robot at frame " + std::to_string(k) + " is the mid-level run's (" + at.dump() + ")");
  return failures == 0 ? 0 : 1;
}

int check_headers_whole(const std::string& info_path, std::size_t count) {
  const nlohmann::json headers = load_json(info_path).at("compare_headers");
  expect(headers.size() == count, "Compare drew " + std::to_string(headers.size()) + " headers");
  for (const nlohmann::json& h : headers) {
    const double lines = std::ceil(h["text_w"].get<double>() / std::max(1.0, h["cell_w"].get<double>()));
    const bool whole = h["height"].get<double>() >= lines * h["line_h"].get<double>() - 0.5;
    expect(whole,
           "header " + h["name"].get<std::string>() + ": " + h.dump() + " needs " + std::to_string(lines) + " line(s)");
  }
  return failures == 0 ? 0 : 1;
}

int check_labels_clear(const std::string& info_path) {
  const nlohmann::json info = load_json(info_path);
  const nlohmann::json& cam = info.at("camera");
  const double ppm = cam.at("pixels_per_m").get<double>();
  const double cx = cam["viewport"][0].get<double>() + 0.5 * cam["viewport"][2].get<double>();
  const double cy = cam["viewport"][1].get<double>() + 0.5 * cam["viewport"][3].get<double>();
  auto to_px = [&](const nlohmann::json& m) {
    return std::array<double, 2>{cx + (m[0].get<double>() - cam["center"][0].get<double>()) * ppm,
                                 cy - (m[1].get<double>() - cam["center"][1].get<double>()) * ppm};
  };
  struct Disc {
    std::string name;
    std::array<double, 2> px;
    double r_px;
  };
  const nlohmann::json& radii = info.at("agent_radii_m");
  std::vector<Disc> discs{{"robot",
                           {info["robot_px"][0].get<double>(), info["robot_px"][1].get<double>()},
                           radii.at("robot").get<double>() * ppm},
                          {"partner", to_px(info.at("partner_m")), radii.at("partner").get<double>() * ppm}};
  for (std::size_t i = 0; i < info.at("people_m").size(); ++i)
    discs.push_back(
        {"person " + std::to_string(i), to_px(info["people_m"][i]), radii.at("people")[i].get<double>() * ppm});
  std::string covered;
  std::size_t n = 0;
  for (const nlohmann::json& b : info.at("label_boxes")) {
    ++n;
    for (const Disc& d : discs) {
      // The box's point nearest the centre is inside the disc (half a pixel of rounding).
      const double nx = std::clamp(d.px[0], b[0].get<double>(), b[2].get<double>());
      const double ny = std::clamp(d.px[1], b[1].get<double>(), b[3].get<double>());
      if (std::hypot(nx - d.px[0], ny - d.px[1]) < d.r_px - 0.5)
        covered += " label " + std::to_string(n - 1) + " on " + d.name + ";";
    }
    for (const auto& [term, seg] : info.at("arrow_segments_px").items()) {
      // Sampled every pixel along the arrow's shaft: a sample strictly inside the box.
      const double ax = seg[0].get<double>(), ay = seg[1].get<double>(), bx = seg[2].get<double>(),
                   by = seg[3].get<double>();
      const int steps = std::max(1, static_cast<int>(std::hypot(bx - ax, by - ay)));
      for (int k = 0; k <= steps; ++k) {
        const double t = static_cast<double>(k) / steps, x = ax + t * (bx - ax), y = ay + t * (by - ay);
        if (x > b[0].get<double>() + 0.5 && x < b[2].get<double>() - 0.5 && y > b[1].get<double>() + 0.5 &&
            y < b[3].get<double>() - 0.5) {
          covered += " label " + std::to_string(n - 1) + " on arrow " + term + ";";
          break;
        }
      }
    }
  }
  // The outcome banner and the viewport's edges: no label under the banner or cut at an edge.
  const nlohmann::json& vp = cam.at("viewport");
  std::string outside;
  for (std::size_t i = 0; i < info["label_boxes"].size(); ++i) {
    const nlohmann::json& b = info["label_boxes"][i];
    const nlohmann::json& o = info.value("outcome_px", nlohmann::json(nullptr));
    if (o.is_array() && b[0].get<double>() < o[2].get<double>() && o[0].get<double>() < b[2].get<double>() &&
        b[1].get<double>() < o[3].get<double>() && o[1].get<double>() < b[3].get<double>())
      covered += " label " + std::to_string(i) + " under the outcome banner;";
    if (b[0].get<double>() < vp[0].get<double>() || b[2].get<double>() > vp[0].get<double>() + vp[2].get<double>() ||
        b[1].get<double>() < vp[1].get<double>() || b[3].get<double>() > vp[1].get<double>() + vp[3].get<double>())
      outside += " " + std::to_string(i);
  }
  expect(n > 0, std::to_string(n) + " labels drawn");
  expect(covered.empty(), "no label covers an agent, a force arrow or the banner (" + covered + ")");
  expect(outside.empty(), "every label inside the viewport (outside:" + outside + ")");
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  try {
    if (a.size() == 3 && a[0] == "screenshot") return check_screenshot(a[1], a[2]);
    if (a.size() == 4 && a[0] == "differ") return check_differ(a[1], a[2], a[3]);
    if (a.size() == 4 && a[0] == "record") return make_recording(a[1], a[2], std::stoull(a[3]));
    if (a.size() == 5 && a[0] == "replay") return check_replay(a[1], a[2], a[3], std::stoul(a[4]));
    if (a.size() == 3 && a[0] == "training") return check_training(a[1], std::stoul(a[2]));
    if (a.size() == 4 && a[0] == "ghost_is_live") return check_ghost_is_live(a[1], std::stoul(a[2]), a[3]);
    if (a.size() == 4 && a[0] == "same_frame") return check_same_frame(a[1], a[2], std::stoul(a[3]));
    if ((a.size() == 6 || a.size() == 7) && a[0] == "probe")
      return check_probe(a[1], a[2], a[3], std::stoi(a[4]), std::stoi(a[5]), a.size() == 7 && a[6] == "absent");
    if (a.size() == 2 && a[0] == "clear") return check_clear(a[1]);
    if (a.size() == 3 && a[0] == "gif") return check_gif(a[1], a[2]);
    if (a.size() == 2 && a[0] == "timeline") return check_timeline(a[1]);
    if ((a.size() == 7 || a.size() == 8) && a[0] == "gif_colour")
      return check_gif_colour(a[1], {std::stoi(a[2]), std::stoi(a[3]), std::stoi(a[4])}, std::stoi(a[5]),
                              std::stoi(a[6]), a.size() == 8 && a[7] == "absent");
    if (a.size() >= 3 && a[0] == "labels_apart")
      return check_labels_apart(a[1], std::stoul(a[2]), {a.begin() + 3, a.end()});
    if (a.size() == 6 && a[0] == "world_pixel")
      return check_world_pixel(a[1], a[2], std::stod(a[3]), std::stod(a[4]), a[5] == "background");
    if (a.size() == 2 && a[0] == "labels_clear") return check_labels_clear(a[1]);
    if (a.size() == 3 && a[0] == "ghost_world") {
      const nlohmann::json info = load_json(a[1]);
      const nlohmann::json& robot = info.at("ghosts").at(std::stoul(a[2])).at("robot");
      std::cout << robot[0].get<double>() << " " << robot[1].get<double>() << "\n";
      return 0;
    }
    if (a.size() == 6 && a[0] == "ghost_is_trial")
      return check_ghost_is_trial(a[1], std::stoul(a[2]), a[3], std::stoull(a[4]), std::stoull(a[5]));
    if (a.size() == 5 && a[0] == "plot_series") return check_plot_series(a[1], a[2], a[3], std::stoi(a[4]));
    if (a.size() == 3 && a[0] == "headers_whole") return check_headers_whole(a[1], std::stoul(a[2]));
    if (a.size() == 5 && a[0] == "ghost_drawn") return check_ghost_drawn(a[1], a[2], std::stoul(a[3]), a[4] == "drawn");
    if (a.size() >= 3 && a[0] == "info") return check_info(a[1], {a.begin() + 2, a.end()});
  } catch (const std::exception& e) {
    std::cerr << "gui_check: " << e.what() << "\n";
    return 2;
  }
  std::cerr << "usage: see the top of tests/gui/gui_check.cpp\n";
  return 2;
}
