// --info's frame report (app/studio/core/frame_report): the document's fields from a frame
// and a camera mapping set by hand.
#include <gtest/gtest.h>

#include "app/studio/core/frame_report.hpp"

namespace sfgm::studio {
namespace {

// 10 px per metre, y up in the world and down on the screen, the origin at (100, 200).
Vec2 to_screen(const Vec2& w) { return {100.0 + 10.0 * w.x(), 200.0 - 10.0 * w.y()}; }

struct Fixture {
  Scenario scenario;
  Frame frame;
  FrameReport report;
  Fixture() {
    scenario.name = "hand made";
    scenario.goal.position = {5.0, 1.0};
    scenario.bounds.min = {-1.0, -2.0};
    scenario.bounds.max = {9.0, 6.0};
    frame.index = 7;
    frame.time_s = 0.7;
    frame.robot.position = {1.0, 2.0};
    frame.partner.position = {0.5, 1.5};
    AgentState person;
    person.position = {3.0, -1.0};
    person.radius_m = 0.25;
    frame.people = {person};
    report.scenario = &scenario;
    report.frame = &frame;
    report.to_screen = &to_screen;
  }
};

TEST(FrameReport, AgentsInMetresAndTheRobotInPixels) {
  Fixture f;
  const nlohmann::json j = to_json(f.report);
  EXPECT_EQ(j["robot_px"], nlohmann::json::array({110.0, 180.0}));
  EXPECT_EQ(j["partner_m"], nlohmann::json::array({0.5, 1.5}));
  EXPECT_EQ(j["people_m"], nlohmann::json::parse("[[3.0, -1.0]]"));
  EXPECT_EQ(j["agent_radii_m"]["people"], nlohmann::json::parse("[0.25]"));
  EXPECT_EQ(j["frame_index"], 7);
  EXPECT_EQ(j["scenario"], "hand made");
  // The bounds as x0, y0 (top), x1, y1 (bottom) on the screen.
  EXPECT_EQ(j["bounds_px"], nlohmann::json::array({90.0, 140.0, 190.0, 220.0}));
  EXPECT_EQ(j["probes"]["goal"]["px"], nlohmann::json::array({150.0, 190.0}));
  EXPECT_TRUE(j["hand"].is_null());
}

TEST(FrameReport, DrawnNotesAndAbsentPartsAsNull) {
  Fixture f;
  f.report.label_boxes.push_back(LabelBox{1, 2, 30, 14, LabelKind::zone});
  f.report.outcome = "";
  f.report.viewport = {0, 20, 640, 480};
  const nlohmann::json j = to_json(f.report);
  EXPECT_EQ(j["label_boxes"], nlohmann::json::parse("[[1.0, 2.0, 30.0, 14.0]]"));
  EXPECT_EQ(j["label_kinds"], nlohmann::json::array({label_kind_name(LabelKind::zone)}));
  EXPECT_EQ(j["camera"]["viewport"], nlohmann::json::array({0.0, 20.0, 640.0, 480.0}));
  EXPECT_TRUE(j["legend_px"].is_null());
  EXPECT_TRUE(j["outcome_px"].is_null());
  EXPECT_TRUE(j["training_playing"].is_null());
  EXPECT_TRUE(j["export"].is_null());
  EXPECT_EQ(j["force_plot_frames"], -1);
  EXPECT_EQ(j["episodes"], 0);

  f.report.legend_px = std::array<float, 4>{0, 400, 640, 500};
  f.report.legend = {"robot", "partner"};
  f.report.export_job = {{"output", "a.gif"}};
  f.report.export_cancel_px = {1, 2, 3, 4};
  f.report.training_playing = "training 1 episode 5";
  const nlohmann::json k = to_json(f.report);
  EXPECT_EQ(k["legend_px"], nlohmann::json::array({0.0, 400.0, 640.0, 500.0}));
  EXPECT_EQ(k["legend"], nlohmann::json::array({"robot", "partner"}));
  EXPECT_EQ(k["export"]["cancel_px"], nlohmann::json::array({1.0, 2.0, 3.0, 4.0}));
  EXPECT_EQ(k["training_playing"], "training 1 episode 5");
}

TEST(FrameReport, ThePathProbeAvoidsLabels) {
  // The longest segment runs from (0, 0) to (10, 0): halfway is (5, 0), at pixel (150, 200).
  const std::vector<Vec2> path = {{-1.0, 0.0}, {0.0, 0.0}, {10.0, 0.0}};
  EXPECT_EQ(global_path_probe(path, {}, &to_screen), Vec2(5.0, 0.0));
  // A label from x 145 to 152 covers pixels 135..162 with the 10 px margin: 0.5, 0.4 and 0.6
  // of the way (150, 140, 160) are covered, 0.3 (pixel 130) is the first clear one.
  const std::vector<LabelBox> boxes = {LabelBox{145, 195, 152, 205, LabelKind::agent}};
  EXPECT_EQ(global_path_probe(path, boxes, &to_screen), Vec2(3.0, 0.0));
  // A label over all the candidates leaves it halfway.
  const std::vector<LabelBox> wide = {LabelBox{100, 195, 200, 205, LabelKind::agent}};
  EXPECT_EQ(global_path_probe(path, wide, &to_screen), Vec2(5.0, 0.0));
}

}  // namespace
}  // namespace sfgm::studio
