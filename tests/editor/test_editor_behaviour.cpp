// The format 3 fields of the property panels (editor/behaviour_fields.hpp): each person's
// reactions, the partner's behaviour and the tier, edited as the studio's panels edit them
// (the field changes, then one commit), undone, validated and saved.
#include <gtest/gtest.h>

#include <string>

#include "core/io/scenario_io.hpp"
#include "editor/behaviour_fields.hpp"
#include "editor/editor_session.hpp"
#include "editor/templates.hpp"

namespace sfgm::editor {
namespace {

EditorSession room_with_a_person() {
  EditorSession s;
  s.open(make_template(Template::empty_room), "room.json");
  s.set_tool(Tool::person);
  s.person_kind = PersonKind::free;
  s.pointer_down({5.0, 6.0}, {}, 0.1);
  s.pointer_up({5.0, 6.0});
  EXPECT_EQ(s.scenario().people.size(), 1u);
  return s;
}

bool has_issue_at(const EditorSession& s, const std::string& pointer) {
  for (const EditIssue& issue : s.validation().issues)
    if (issue.location == pointer) return true;
  return false;
}

TEST(EditorBehaviour, EachPersonFlagIsOneUndoStepAndIsSaved) {
  EditorSession s = room_with_a_person();
  for (const PersonFlag& flag : kPersonFlags) {
    SCOPED_TRACE(flag.label);
    EXPECT_TRUE(s.scenario().people[0].*flag.member);  // the default: he reacts and gives way
    s.edit().people[0].*flag.member = false;           // the checkbox
    EXPECT_TRUE(s.commit());
    const std::string file = ::testing::TempDir() + "editor_flags.json";
    save_scenario(s.scenario(), file);
    const Scenario back = load_scenario(file);
    EXPECT_FALSE(back.people[0].*flag.member);
    EXPECT_EQ(scenario_to_json(back).at("version"), 3);
    EXPECT_TRUE(s.undo());
    EXPECT_TRUE(s.scenario().people[0].*flag.member);
  }
}

TEST(EditorBehaviour, PartnerNumbersAreCheckedWhileEditing) {
  EditorSession s = room_with_a_person();
  // A least speed above the partner's top speed is reported at its pointer.
  s.edit().partner.behaviour.*kPartnerNumbers[0].member = s.scenario().partner.max_speed_mps + 0.5;
  s.commit();
  EXPECT_TRUE(has_issue_at(s, "/partner/behaviour/min_speed_mps"));
  s.undo();
  EXPECT_FALSE(has_issue_at(s, "/partner/behaviour/min_speed_mps"));
  // Pauses every 6-4 s: min above max.
  s.edit().partner.behaviour.*kPartnerNumbers[1].member = 6.0;
  s.edit().partner.behaviour.*kPartnerNumbers[2].member = 4.0;
  s.edit().partner.behaviour.*kPartnerNumbers[4].member = 2.0;
  s.commit();
  EXPECT_TRUE(has_issue_at(s, "/partner/behaviour/pause_every_s"));
  s.edit().partner.behaviour.pause_every_max_s = 9.0;
  s.edit().partner.behaviour.right_of_way = false;
  s.commit();
  EXPECT_TRUE(s.validation().ok());
  const Scenario back = parse_scenario(scenario_text(s.scenario()), "back.json");
  EXPECT_DOUBLE_EQ(back.partner.behaviour.pause_every_max_s, 9.0);
  EXPECT_FALSE(back.partner.behaviour.right_of_way);
}

TEST(EditorBehaviour, TierComboRoundTrips) {
  EditorSession s = room_with_a_person();
  EXPECT_EQ(tier_choice(s.scenario()), 0);
  set_tier_choice(s.edit(), 3);
  EXPECT_TRUE(s.commit());
  EXPECT_EQ(s.scenario().tier, "hard");
  EXPECT_EQ(scenario_to_json(s.scenario()).at("tier"), "hard");
  set_tier_choice(s.edit(), 0);
  s.commit();
  EXPECT_FALSE(scenario_to_json(s.scenario()).contains("tier"));
  EXPECT_EQ(tier_choice(parse_scenario(scenario_text(s.scenario()), "x.json")), 0);
}

}  // namespace
}  // namespace sfgm::editor
