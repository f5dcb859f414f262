// Recorded crowds (scenario format 3, crowd_tracks): the entries are read, checked and their
// files loaded relative to the scenario; the replayed people follow the file's positions,
// interpolated, exactly; the LRF, the state and the forces see them; a replay is
// deterministic; recordings carry each one's track_id.
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/atomic_file.hpp"
#include "core/io/scenario_io.hpp"
#include "core/io/scenario_save_as.hpp"
#include "core/io/tracks/track_set.hpp"
#include "core/io/trajectory_io.hpp"
#include "core/model/parameters.hpp"
#include "core/sim/crowd_alone.hpp"
#include "core/sim/episode.hpp"
#include "core/sim/replayed_crowd.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/support/track_files.hpp"

namespace sfgm {
namespace {

using test::obsmat_row;

// Person 7 walks along y = 1 from x = 3 to x = 15 between track times 100 and 112 s (rows every
// 0.4 s, as seq_hotel's 10 frames at 25 Hz, with a wobble so the interpolation matters);
// person 9 stands at (8, 3.2) from 104 s to 106 s; person 4 is seen only before the window.
std::string hotel_rows() {
  std::string rows;
  for (int k = 0; k <= 30; ++k) {
    const double frame = 2500.0 + 10.0 * k;
    rows += obsmat_row(frame, 7, 3.0 + 0.4 * k, 1.0 + (k % 2 == 0 ? 0.0 : 0.05));
  }
  for (int k = 0; k <= 5; ++k) rows += obsmat_row(2600.0 + 10.0 * k, 9, 8.0, 3.2);
  rows += obsmat_row(100, 4, 1, 1) + obsmat_row(110, 4, 1.2, 1);
  return rows;
}

// The corridor with the crowd_tracks entry, as a v3 file beside its track file.
std::string scenario_text_with(const std::string& crowd_tracks) {
  Scenario s = test::corridor();
  s.name = "recorded_test";
  std::string text = scenario_text(s);
  const std::size_t end = text.rfind('}');
  text = text.substr(0, end);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  text += ",\n  \"crowd_tracks\": " + crowd_tracks + "\n}\n";
  const std::size_t version = text.find("\"version\": ");
  text.replace(version, std::string("\"version\": 1").size(), "\"version\": 3");
  return text;
}

const char* kEntry =
    R"([{"file": "hotel_obsmat.txt", "format": "eth-obsmat", "frame_rate_hz": 25,
      "window_s": [100, 160], "transform": {"translate": [0, 0], "rotate_deg": 0,
      "swap_xy": false, "flip_x": false, "flip_y": false}, "radius_m": 0.2}])";

std::string issues_of(const std::filesystem::path& file) {
  try {
    load_scenario(file);
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

TEST(Replay, AVersion3ScenarioLoadsItsTracksFromItsFolder) {
  const test::TempFolder folder("replay_load");
  folder.write("hotel_obsmat.txt", hotel_rows());
  const Scenario s = load_scenario(folder.write("s.json", scenario_text_with(kEntry)));
  ASSERT_EQ(s.crowd_tracks.size(), 1u);
  const CrowdTracks& c = s.crowd_tracks[0];
  EXPECT_EQ(c.file, "hotel_obsmat.txt");
  EXPECT_EQ(c.format, TrackFormat::eth_obsmat);
  EXPECT_EQ(c.window_start_s, 100.0);
  EXPECT_EQ(c.window_end_s, 160.0);
  ASSERT_TRUE(c.replay);
  ASSERT_EQ(c.replay->size(), 2u);  // person 4 is outside the window
  EXPECT_EQ((*c.replay)[0].id, 7);
  EXPECT_NEAR((*c.replay)[1].time_s.front(), 4.0, 1e-12);
  // Saved and loaded again: the same entry, version 3.
  const std::string saved = scenario_text(s);
  EXPECT_NE(saved.find("\"version\": 3"), std::string::npos);
  const Scenario again = load_scenario(folder.write("again.json", saved));
  EXPECT_EQ(scenario_text(again), saved);
}

// Saved as into another folder, a scenario takes its track file (and a ucy-vsp homography)
// along, so the new file's crowd_tracks resolve; what cannot be made to resolve is refused with
// nothing written.
TEST(Replay, SavingIntoAnotherFolderCopiesTheTrackFileOrRefuses) {
  const test::TempFolder from("replay_save_from"), to("replay_save_to");
  from.write("hotel_obsmat.txt", hotel_rows());
  const std::filesystem::path source = from.write("s.json", scenario_text_with(kEntry));
  Scenario s = load_scenario(source);
  const std::filesystem::path target = to.path() / "sub" / "copy.json";
  std::filesystem::create_directories(target.parent_path());
  const std::vector<TrackFileCopy> copies = save_scenario_as(s, target, from.path());
  ASSERT_EQ(copies.size(), 1u);
  EXPECT_EQ(copies[0].to, target.parent_path() / "hotel_obsmat.txt");
  EXPECT_EQ(read_file(copies[0].to), hotel_rows());
  const Scenario copy = load_scenario(target);  // resolves: the replay is the original's
  ASSERT_TRUE(copy.crowd_tracks[0].replay);
  EXPECT_EQ(copy.crowd_tracks[0].replay->size(), s.crowd_tracks[0].replay->size());
  EXPECT_EQ(copied_note(copies), " (copied hotel_obsmat.txt beside it)");
  // Again: the same bytes are there, nothing to copy; into its own folder, nothing either.
  EXPECT_TRUE(save_scenario_as(s, target, from.path()).empty());
  EXPECT_TRUE(save_scenario_as(s, source, from.path()).empty());

  // Another file under that name in the new folder: refused, neither file written.
  const test::TempFolder other("replay_save_other");
  other.write("hotel_obsmat.txt", "1 2 3 4 5 6 7 8\n");
  try {
    save_scenario_as(s, other.path() / "x.json", from.path());
    ADD_FAILURE() << "saved over another track file";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("x.json: /crowd_tracks/0/file: \"hotel_obsmat.txt\" is in "),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("nothing was saved"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(other.path() / "x.json"));
  EXPECT_EQ(read_file(other.path() / "hotel_obsmat.txt"), "1 2 3 4 5 6 7 8\n");
  // The source gone (or the old folder unknown): refused, nothing written.
  const test::TempFolder empty("replay_save_empty");
  EXPECT_THROW(save_scenario_as(s, empty.path() / "y.json", {}), FileError);
  std::filesystem::remove(from.path() / "hotel_obsmat.txt");
  EXPECT_THROW(save_scenario_as(s, empty.path() / "y.json", from.path()), FileError);
  EXPECT_FALSE(std::filesystem::exists(empty.path() / "y.json"));
  // A name leaving the folder cannot be copied beside it.
  s.crowd_tracks[0].file = "../hotel_obsmat.txt";
  EXPECT_THROW(save_scenario_as(s, empty.path() / "y.json", from.path()), FileError);
  EXPECT_FALSE(std::filesystem::exists(empty.path() / "y.json"));
}

TEST(Replay, SavingAUcyScenarioCopiesItsHomographyToo) {
  const test::TempFolder from("replay_save_vsp_from"), to("replay_save_vsp_to");
  Scenario s = test::corridor();
  CrowdTracks c;
  c.file = "crowd.vsp";
  c.format = TrackFormat::ucy_vsp;
  c.homography = "H.txt";
  s.crowd_tracks.push_back(c);
  from.write("crowd.vsp", "1\n2 - Num of control points\n0 0 0 0\n10 0 25 0\n");
  from.write("H.txt", "0.1 0 0\n0 0.1 0\n0 0 1\n");
  const std::vector<TrackFileCopy> copies = save_scenario_as(s, to.path() / "u.json", from.path());
  ASSERT_EQ(copies.size(), 2u);
  EXPECT_EQ(read_file(to.path() / "crowd.vsp"), read_file(from.path() / "crowd.vsp"));
  EXPECT_EQ(read_file(to.path() / "H.txt"), read_file(from.path() / "H.txt"));
  EXPECT_TRUE(std::filesystem::exists(to.path() / "u.json"));
}

TEST(Replay, EntriesAreCheckedWithTheirLocation) {
  const test::TempFolder folder("replay_check");
  folder.write("hotel_obsmat.txt", hotel_rows());
  auto issues = [&](const std::string& entry) { return issues_of(folder.write("s.json", scenario_text_with(entry))); };
  const std::string window =
      issues(R"([{"file": "hotel_obsmat.txt", "format": "eth-obsmat", "frame_rate_hz": 25, "window_s": [60, 20]}])");
  EXPECT_NE(window.find("/crowd_tracks/0/window_s: the window must end after it starts"), std::string::npos) << window;
  const std::string empty =
      issues(R"([{"file": "hotel_obsmat.txt", "format": "eth-obsmat", "frame_rate_hz": 25, "window_s": [500, 560]}])");
  EXPECT_NE(empty.find("/crowd_tracks/0/window_s: the window [500, 560] s holds no row"), std::string::npos) << empty;
  const std::string missing =
      issues(R"([{"file": "nowhere.txt", "format": "trajnet", "frame_rate_hz": 25, "window_s": [0, 60]}])");
  EXPECT_NE(missing.find("/crowd_tracks/0/file: cannot be replayed"), std::string::npos) << missing;
  EXPECT_NE(missing.find("nowhere.txt"), std::string::npos) << missing;
  const std::string transform = issues(
      R"([{"file": "hotel_obsmat.txt", "format": "eth-obsmat", "frame_rate_hz": 25, "window_s": [0, 60],
           "transform": {"rotate_deg": 720, "mirror": true}}])");
  EXPECT_NE(transform.find("/crowd_tracks/0/transform"), std::string::npos) << transform;
  const std::string vsp =
      issues(R"([{"file": "hotel_obsmat.txt", "format": "ucy-vsp", "frame_rate_hz": 25, "window_s": [0, 60]}])");
  EXPECT_NE(vsp.find("/crowd_tracks/0/homography: a ucy-vsp file is in pixels"), std::string::npos) << vsp;
  // The file's own problem, with its line, inside the scenario's message.
  folder.write("bad.txt", "0 1 1 1\n10 1 x 1\n");
  const std::string bad =
      issues(R"([{"file": "bad.txt", "format": "trajnet", "frame_rate_hz": 25, "window_s": [0, 60]}])");
  EXPECT_NE(bad.find("bad.txt: line 2: field 3 is \"x\""), std::string::npos) << bad;
  // Version 2 files know no crowd_tracks.
  std::string v2 = scenario_text_with(kEntry);
  v2.replace(v2.find("\"version\": 3"), 12, "\"version\": 2");
  EXPECT_NE(issues_of(folder.write("v2.json", v2)).find("crowd_tracks"), std::string::npos);
}

Trajectory run(const Scenario& s, int decisions) {
  Episode episode(s, 3);
  const Decision mid = Decision::of_levels(mid_levels());
  for (int k = 0; k < decisions && !episode.done(); ++k) episode.step(mid);
  return episode.trajectory();
}

TEST(Replay, RecordedPositionsAreTheFilesInterpolated) {
  const test::TempFolder folder("replay_exact");
  const auto file = folder.write("hotel_obsmat.txt", hotel_rows());
  Scenario s = load_scenario(folder.write("s.json", scenario_text_with(kEntry)));
  s.robot_start.position = Vec2(2.0, 3.3);  // out of person 7's way
  s.partner.start = Vec2(0.5, 3.3);
  TrackReadOptions o;
  o.frame_rate_hz = 25.0;
  const TrackSet set = load_tracks(file, o);  // the file itself, read again
  const Trajectory t = run(s, 80);
  ASSERT_GE(t.frames.size(), 60u);
  const int first = static_cast<int>(s.people.size());
  std::size_t compared = 0;
  for (const Frame& f : t.frames) {
    ASSERT_EQ(f.track_ids, (std::vector<std::int64_t>{7, 9}));
    ASSERT_EQ(f.people.size(), 2u);
    for (std::size_t k = 0; k < 2; ++k) {
      // The file's rows of this person at track time 100 + t, interpolated here by hand.
      const Track& track = set.tracks[k == 0 ? 1 : 2];
      const double t_track = 100.0 + f.time_s;
      if (t_track < track.time_s.front() - 1e-9 || t_track > track.time_s.back() + 1e-9) {
        EXPECT_GT(f.people[static_cast<std::size_t>(first) + k].position.x(), 500.0);  // parked outside
        continue;
      }
      std::size_t i = 0;
      while (i + 2 < track.time_s.size() && track.time_s[i + 1] < t_track) ++i;
      const double u = (t_track - track.time_s[i]) / (track.time_s[i + 1] - track.time_s[i]);
      const Vec2 expected = track.position[i] + u * (track.position[i + 1] - track.position[i]);
      EXPECT_NEAR((f.people[static_cast<std::size_t>(first) + k].position - expected).norm(), 0.0, 2e-6)
          << "t " << f.time_s << " person " << k;
      ++compared;
    }
  }
  EXPECT_GT(compared, 80u);
  // Walking person 7 faces +x (finite differences), at about 1 m/s.
  const Frame& mid = t.frames[30];
  EXPECT_NEAR(std::cos(mid.people[0].heading_rad), 1.0, 0.02);
  EXPECT_NEAR(mid.people[0].velocity.x(), 1.0, 0.05);
}

TEST(Replay, TheRobotSensesAndAvoidsReplayedPeopleAndTheReplayIsDeterministic) {
  const test::TempFolder folder("replay_sense");
  folder.write("hotel_obsmat.txt", hotel_rows());
  Scenario s = load_scenario(folder.write("s.json", scenario_text_with(kEntry)));
  s.robot_start.position = Vec2(2.5, 3.2);  // person 9 stands at (8, 3.2) from t = 4 s
  s.partner.start = Vec2(1.3, 3.2);
  Episode episode(s, 5);
  const Decision mid = Decision::of_levels(mid_levels());
  while (!episode.done() && episode.world().time_s() < 4.05) episode.step(mid);
  ASSERT_FALSE(episode.done()) << status_name(episode.status());
  const Observation& o = episode.observation();
  bool person_seen = false;
  for (HitKind k : o.scan.hit_kinds) person_seen = person_seen || k == HitKind::person;
  EXPECT_TRUE(person_seen) << episode.world().robot().position.transpose() << " / "
                           << episode.world().person(1).position.transpose() << " at " << episode.world().time_s();
  ASSERT_TRUE(o.force_inputs.closest_person.has_value());
  EXPECT_NEAR((o.force_inputs.closest_person->position - Vec2(8.0, 3.2)).norm(), 0.0, 0.6);
  const Trajectory a = run(s, 150), b = run(s, 150);
  EXPECT_EQ(trajectory_hash(a), trajectory_hash(b));
}

TEST(Replay, ThePeopleAloneRunReplaysTheRecordedPeopleBesideTheCrowd) {
  // ped_extra_time_s's rerun without the robot and the partner: one entry per person of the
  // scenario's own crowd (it once read past scenario.people for the replayed ones and
  // crashed), and the replayed people are where the recording puts them.
  const test::TempFolder folder("replay_alone");
  folder.write("hotel_obsmat.txt", hotel_rows());
  Scenario s = load_scenario(folder.write("s.json", scenario_text_with(kEntry)));
  PersonSpec walker;
  walker.name = "w";
  walker.kind = PersonKind::route;
  walker.start = {1.0, 3.0};
  walker.waypoints = {{3.0, 3.0}};
  s.people.push_back(walker);
  const std::vector<double> ends = route_end_times_alone(s, 3, 20.0);
  ASSERT_EQ(ends.size(), s.people.size());
  EXPECT_NEAR(ends.back(), 2.0, 0.5);  // 2 m at 1 m/s, plus the start from rest
}

TEST(Replay, PauseOnCollideStopsOneAfterAContact) {
  const test::TempFolder folder("replay_pause");
  folder.write("hotel_obsmat.txt", hotel_rows());
  Scenario s = load_scenario(folder.write("s.json", scenario_text_with(kEntry)));
  s.robot_start.position = Vec2(2.0, 3.3);
  s.partner.start = Vec2(0.5, 3.3);
  PersonSpec standing;
  standing.start = Vec2(9.0, 1.0);  // on person 7's line
  s.people.push_back(standing);
  const Trajectory through = run(s, 100);
  EXPECT_GT(through.frames.back().people[1].position.x(), 12.0);  // walks on through the contact
  s.crowd_tracks[0].pause_on_collide = true;
  const Trajectory paused = run(s, 100);
  EXPECT_LT(paused.frames.back().people[1].position.x(), 9.0);  // stopped at the contact
}

TEST(Replay, RecordingsCarryTrackIds) {
  const test::TempFolder folder("replay_record");
  folder.write("hotel_obsmat.txt", hotel_rows());
  const Scenario s = load_scenario(folder.write("s.json", scenario_text_with(kEntry)));
  const Trajectory t = run(s, 5);
  const std::string text = trajectory_to_jsonl(t, s);
  EXPECT_NE(text.find("\"track_id\":7"), std::string::npos);
  const auto file = folder.path() / "run.jsonl";
  write_trajectory(t, s, file);
  const RecordedEpisode back = read_trajectory(file);
  ASSERT_FALSE(back.trajectory.frames.empty());
  EXPECT_EQ(back.trajectory.frames[0].track_ids, (std::vector<std::int64_t>{7, 9}));
}

}  // namespace
}  // namespace sfgm
