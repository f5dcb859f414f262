#pragma once
// What the viewport shows, as DebugDraw calls: the scenario's obstacles and goal, the
// agents of one recorded Frame and the layers that explain the robot's decision (force
// vectors of eq. 1-15, LRF scan, Hall's proxemic zones, the interaction ellipse, the state
// zones of Fig. 3, trails). Headless: no GL here; the studio's renderer implements
// DebugDraw.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/base/scenario.hpp"
#include "core/draw/debug_draw.hpp"
#include "core/model/state.hpp"
#include "core/sim/robot_spec.hpp"
#include "core/sim/trajectory.hpp"

namespace sfgm {

// The force terms drawn at the robot, in the order of the legend.
enum class ForceTerm : std::size_t { g, kappa, h, rho, alpha, beta, guide };
constexpr std::size_t kForceTermCount = 7;
const char* force_term_name(ForceTerm term);  // "F_g", "F_kappa", ...
Vec2 force_term_vector(const ForceBreakdown& forces, ForceTerm term);
inline ForceTerm force_term_at(std::size_t i) { return static_cast<ForceTerm>(i); }

// The people's own terms (PersonForces), in the order of the legend.
enum class PersonForceTerm : std::size_t { goal, people, robot, anticipation, walls };
constexpr std::size_t kPersonForceTermCount = 5;
const char* person_force_name(PersonForceTerm term);  // "goal", "people", "robot", "avoid", "walls"
Vec2 person_force_vector(const PersonForces& forces, PersonForceTerm term);

struct SceneLayers {
  bool obstacles = true;
  bool goal = true;
  bool robot = true;
  bool partner = true;
  bool people = true;
  bool routes = true;
  bool lrf = true;  // rays and hit points
  bool forces = true;
  bool proxemics = false;  // Hall: intimate 0.45, personal 1.2, social 3.6 m
  bool interaction_ellipse = false;
  bool state_zones = false;  // Fig. 3, active zones lit
  bool trails = true;
  bool path = true;            // the global path e0 follows and e0's aim point (the local goal)
  bool people_forces = false;  // each person's own social-force terms (Frame::people_forces)
  std::array<bool, kForceTermCount> force_terms{true, true, true, true, true, true, true};

  void set_all(bool on);
};

// Every on/off layer of SceneLayers (force_terms aside): set_all walks this list, and the
// studio names each entry for its settings file and --layers (app/studio/scene_layer_names).
constexpr std::size_t kSceneLayerCount = 14;
const std::array<bool SceneLayers::*, kSceneLayerCount>& scene_layer_members();

struct ScenePalette {
  Color background{0.106f, 0.114f, 0.125f, 1.0f};
  Color obstacle_fill{0.30f, 0.32f, 0.36f, 1.0f};
  Color obstacle_outline{0.58f, 0.60f, 0.66f, 1.0f};
  Color bounds{0.32f, 0.34f, 0.38f, 1.0f};
  Color wall{0.78f, 0.80f, 0.86f, 1.0f};  // walls are drawn thick, the bounds thin
  Color global_path{0.55f, 0.95f, 0.62f, 0.75f};
  Color robot{1.00f, 0.60f, 0.12f, 1.0f};
  Color robot_outline{1.00f, 0.85f, 0.55f, 1.0f};
  Color partner{0.22f, 0.80f, 0.95f, 1.0f};
  Color person{0.74f, 0.58f, 0.96f, 1.0f};
  // People of recorded crowds (scenario format 3): sand, apart from the robot's orange and the
  // simulated people's lavender.
  Color replayed{0.86f, 0.74f, 0.52f, 1.0f};
  Color goal{0.30f, 0.86f, 0.42f, 1.0f};
  Color lrf_ray{0.95f, 0.20f, 0.26f, 0.16f};
  Color lrf_hit_obstacle{1.00f, 0.28f, 0.32f, 1.0f};
  Color lrf_hit_agent{1.00f, 0.55f, 0.75f, 1.0f};
  Color intimate{0.95f, 0.25f, 0.25f, 0.16f};
  Color personal{0.95f, 0.70f, 0.20f, 0.08f};
  Color social{0.35f, 0.60f, 0.95f, 0.45f};
  Color ellipse{1.00f, 0.60f, 0.12f, 0.75f};
  Color zone_outline{0.70f, 0.72f, 0.78f, 0.22f};
  Color zone_static_active{1.00f, 0.85f, 0.20f, 0.30f};
  Color zone_dynamic_active{1.00f, 0.35f, 0.65f, 0.30f};
  Color zone_partner_active{0.22f, 0.80f, 0.95f, 0.22f};
  Color hand{1.00f, 0.92f, 0.47f, 0.9f};  // drag to perturb: agent to the mouse
  std::array<Color, kForceTermCount> forces{{
      {0.60f, 0.95f, 0.20f, 1.0f},  // F_g
      {1.00f, 0.40f, 0.72f, 1.0f},  // F_kappa
      {0.95f, 0.80f, 0.25f, 1.0f},  // F_h
      {0.35f, 0.62f, 1.00f, 1.0f},  // F_rho
      {0.30f, 0.95f, 0.85f, 1.0f},  // F_alpha
      {0.72f, 0.50f, 1.00f, 1.0f},  // F_beta
      {0.97f, 0.97f, 0.97f, 1.0f},  // F_guide
  }};
  std::array<Color, kPersonForceTermCount> people_forces{{
      {0.60f, 0.95f, 0.20f, 0.95f},  // goal (as F_g)
      {1.00f, 0.40f, 0.72f, 0.95f},  // people (as F_kappa)
      {1.00f, 0.60f, 0.12f, 0.95f},  // robot (the robot's orange)
      {0.30f, 0.95f, 0.85f, 0.95f},  // anticipation
      {0.78f, 0.80f, 0.86f, 0.95f},  // walls (the walls' grey)
  }};
};

enum class ForceLength { logarithmic, linear };

struct SceneView {
  double metres_per_pixel = 0.025;     // sizes arrows and markers in screen terms
  double force_scale_m_per_N = 0.005;  // arrow length per newton (linear lengths)
  // Logarithmic (default): length = log_scale_m * log10(1 + |F| / 1 N), so 1 N, 10 N, 35 N
  // and 1333 N all read on one screen; linear: force_scale_m_per_N * |F|.
  ForceLength force_length = ForceLength::logarithmic;
  double log_scale_m = 0.6;
  // F_g and F_guide as the velocity they ask for, F tau / m (m/s, drawn 1 m per m/s): at
  // rest F_g is m v0 / tau = 1333 N, a spike that says only "go towards e0".
  bool drive_as_velocity = true;
  double relaxation_time_s = 0.015;  // tau (RobotConstants)
  bool local_goal = true;            // the line from the robot to e0's aim point
  // The global path e0 follows (path_planner.hpp); null or empty: not drawn.
  const std::vector<Vec2>* global_path = nullptr;
  double wall_width_px = 3.0;      // walls (open polylines) as strokes this wide; the bounds stay 1 px
  std::size_t trail_frames = 600;  // how far back the trails reach
  int lrf_ray_stride = 1;          // draw every n-th beam
  RobotSpec robot_body;
  StateGeometry zones;
};

// One force arrow as drawn at the robot: where its tip is and what it stands for, so the
// studio can label it (name and newtons, or m/s for the drive terms) in its overlay.
struct ForceArrow {
  ForceTerm term = ForceTerm::g;
  Vec2 from{0, 0}, tip{0, 0};
  double newtons = 0.0;
  double velocity_mps = -1.0;  // >= 0: drawn as the velocity F tau / m
  bool cut = false;            // longer than the screen allows: drawn cut with a double bar
};
std::vector<ForceArrow> force_arrows(const Frame& frame, const SceneLayers& layers, const SceneView& view);

// One of a person's own force arrows (people-forces layer), m/s^2 per unit mass.
struct PersonForceArrow {
  std::size_t person = 0;
  PersonForceTerm term = PersonForceTerm::goal;
  Vec2 from{0, 0}, tip{0, 0};
  double mps2 = 0.0;
  bool cut = false;
};
std::vector<PersonForceArrow> people_force_arrows(const Frame& frame, const SceneView& view);
void draw_people_forces(DebugDraw& draw, const Frame& frame, const SceneView& view, const ScenePalette& palette);
// The hand of drag to perturb (Frame::hand): a line from the held agent to where it is
// pulled, a dot there and a ring round the agent. Nothing without a hand.
void draw_hand(DebugDraw& draw, const Frame& frame, double metres_per_pixel, const ScenePalette& palette);

// Frames [0, end) of one episode, for the trails; end is one past the frame shown.
struct SceneHistory {
  const std::vector<Frame>* frames = nullptr;
  std::size_t end = 0;
};

void draw_scene(DebugDraw& draw, const Scenario& scenario, const Frame& frame, const SceneLayers& layers,
                const SceneView& view, const ScenePalette& palette, const SceneHistory& history = {});

// Where the studio writes each state zone's name (s0-s4, d0-d4, p0-p3, Fig. 3) so the
// inspector's "d1+d4" can be found in the picture: inside the sector, at its middle bearing.
struct ZoneMark {
  std::string name;
  Vec2 at{0, 0};
  bool active = false;  // the frame's state has this zone lit
};
std::vector<ZoneMark> state_zone_marks(const Frame& frame, const StateGeometry& zones);

// Pieces, for the editor and tests.
// wall_width_m > 0: walls (open or closed polylines) as strokes of that width, not 1-px lines.
void draw_obstacles(DebugDraw& draw, const Scenario& scenario, const ScenePalette& palette, double wall_width_m = 0.0);
// A stroke of width `width_m` from a to b (a quad), for walls and the global path.
void draw_thick_segment(DebugDraw& draw, const Vec2& a, const Vec2& b, double width_m, const Color& color);
void draw_p3dx(DebugDraw& draw, const AgentState& robot, const RobotSpec& body, const Color& fill,
               const Color& outline);
void draw_arrow(DebugDraw& draw, const Vec2& from, const Vec2& to, double width_m, const Color& color);
// Outline of an annular sector (bearing from `start_rad` to `end_rad` counter-clockwise).
std::vector<Vec2> annular_sector(const Vec2& center, double inner_m, double outer_m, double start_rad, double end_rad,
                                 int segments);

}  // namespace sfgm
