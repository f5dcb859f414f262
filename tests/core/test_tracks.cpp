// The recorded-track readers (core/io/tracks): ETH/BIWI obsmat, TrajNet text, UCY .vsp with
// its homography, the summary `sfgm tracks` prints, and the window and transform a scenario's
// crowd_tracks applies. Every file is written here.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/io/json_reader.hpp"
#include "core/io/tracks/track_summary.hpp"
#include "core/io/tracks/track_window.hpp"
#include "tests/support/cli_run.hpp"
#include "tests/support/track_files.hpp"

namespace sfgm {
namespace {

using test::obsmat_row;

TrackReadOptions options(TrackFormat format, double rate_hz) {
  TrackReadOptions o;
  o.format = format;
  o.frame_rate_hz = rate_hz;
  return o;
}

// The message of the FileError that `read` throws ("" if it throws none).
template <class F>
std::string refusal(F read) {
  try {
    read();
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

TEST(Tracks, ObsmatRowsBecomeTracksInTimeWithFrameOverRate) {
  // Person 2's rows out of order, person 1's z and velocities ignored; seq_eth's 15 Hz.
  const std::string text = obsmat_row(780, 1, 8.5, 3.5) + obsmat_row(792, 2, -1.0, 2.0) +
                           obsmat_row(786, 1, 9.0, 3.75) + obsmat_row(786, 2, -1.5, 2.5);
  const TrackSet set = parse_tracks(text, "obsmat.txt", options(TrackFormat::eth_obsmat, 15.0));
  ASSERT_EQ(set.tracks.size(), 2u);
  EXPECT_EQ(set.rows, 4u);
  EXPECT_EQ(set.skipped_rows, 0u);
  const Track& one = set.tracks[0];
  EXPECT_EQ(one.id, 1);
  ASSERT_EQ(one.time_s.size(), 2u);
  EXPECT_DOUBLE_EQ(one.time_s[0], 52.0);  // 780 / 15
  EXPECT_DOUBLE_EQ(one.time_s[1], 52.4);
  EXPECT_DOUBLE_EQ(one.position[1].x(), 9.0);
  EXPECT_DOUBLE_EQ(one.position[1].y(), 3.75);  // pos_y is the fifth field
  const Track& two = set.tracks[1];
  EXPECT_DOUBLE_EQ(two.time_s[0], 786.0 / 15.0);
  EXPECT_DOUBLE_EQ(two.position[0].x(), -1.5);
}

TEST(Tracks, UnknownValuesAreSkippedAndCounted) {
  std::string obsmat = obsmat_row(0, 1, 1, 1) + obsmat_row(10, 1, 2, 2);
  obsmat += "2.0e+01 1.0e+00 ? 0 3.0 0 0 0\n";          // unknown x: skipped
  obsmat += "2.0e+01 2.0e+00 1.0 0 3.0 nan nan nan\n";  // unknown velocities only: used
  const TrackSet eth = parse_tracks(obsmat, "o.txt", options(TrackFormat::eth_obsmat, 25.0));
  EXPECT_EQ(eth.skipped_rows, 1u);
  EXPECT_EQ(eth.rows, 3u);
  // A TrajNet test file: observed rows, then the hidden future as `?`; tabs or spaces.
  const std::string trajnet = "0\t1\t1.5\t2.5\n10 1 2.0 3.0\n20\t1\t?\t?\n30 1 ? ?\n0 2 4 4\n20 2 NaN 1\n";
  const TrackSet tn = parse_tracks(trajnet, "t.txt", options(TrackFormat::trajnet, 25.0));
  EXPECT_EQ(tn.skipped_rows, 3u);
  EXPECT_EQ(tn.rows, 3u);
  ASSERT_EQ(tn.tracks.size(), 2u);
  EXPECT_DOUBLE_EQ(tn.tracks[0].time_s[1], 0.4);  // 10 / 25
  EXPECT_EQ(summarize_tracks(tn).skipped_rows, 3u);
}

TEST(Tracks, BadRowsAreRefusedWithTheirLine) {
  const std::string message =
      refusal([] { parse_tracks("0 1 1 1\n10 1 2\n20 1 x 1\n", "walk.txt", options(TrackFormat::trajnet, 25.0)); });
  EXPECT_NE(message.find("walk.txt: line 2: has 3 fields, a TrajNet row has 4"), std::string::npos) << message;
  EXPECT_NE(message.find("walk.txt: line 3: field 3 is \"x\""), std::string::npos) << message;
  const std::string twice =
      refusal([] { parse_tracks("0 1 1 1\n10 1 2 2\n0 1 5 5\n", "twice.txt", options(TrackFormat::trajnet, 25.0)); });
  EXPECT_NE(twice.find("twice.txt: line 3: person 1 already has a row at this frame (line 1)"), std::string::npos)
      << twice;
  const std::string fraction = refusal([] {
    parse_tracks(obsmat_row(0, 1, 0, 0) + "1 1.5 0 0 0 0 0 0\n", "o.txt", options(TrackFormat::eth_obsmat, 25.0));
  });
  EXPECT_NE(fraction.find("o.txt: line 2: the person id (field 2) must be a whole number"), std::string::npos)
      << fraction;
}

TEST(Tracks, HomographyMapsKnownPoints) {
  // x = 2u + 1, y = 3v - 1, w = 1: (1, 1) -> (3, 2).
  const Homography affine = parse_homography("2 0 1\n0 3 -1\n0 0 1\n", "H.txt");
  EXPECT_EQ(*affine.apply(Vec2(1, 1)), Vec2(3, 2));
  EXPECT_EQ(*affine.apply(Vec2(-0.5, 0)), Vec2(0, -1));
  // A projective row: w = 0.5 u + 1, so (2, 4) -> (2, 4) / 2.
  const Homography projective = parse_homography("1 0 0 0 1 0 0.5 0 1", "H.txt");
  EXPECT_EQ(*projective.apply(Vec2(2, 4)), Vec2(1, 2));
  EXPECT_FALSE(projective.apply(Vec2(-2, 0)).has_value());  // w = 0
  EXPECT_NE(refusal([] { parse_homography("1 0 0\n0 1 0\n", "H.txt"); }).find("has 9 numbers"), std::string::npos);
}

TEST(Tracks, UcyVspSplinesGoThroughTheHomography) {
  // Two splines, pixels with the origin at the image centre; 1 px = 0.02 m, offset (5, 6).
  const std::string vsp =
      "2 - Num of splines\n"
      "3 - Num of control points\n"
      "100 -50 10 90\n"
      "110 -50 20 90\n"
      "120 -40 30 90\n"
      "2 - Num of control points\n"
      "-10 0 15 0\n"
      "? 5 25 0\n";
  TrackReadOptions o = options(TrackFormat::ucy_vsp, 25.0);
  o.homography = parse_homography("0.02 0 5\n0 0.02 6\n0 0 1\n", "H.txt");
  const TrackSet set = parse_tracks(vsp, "zara.vsp", o);
  ASSERT_EQ(set.tracks.size(), 2u);
  EXPECT_EQ(set.tracks[0].id, 1);
  EXPECT_EQ(set.tracks[1].id, 2);
  EXPECT_EQ(set.skipped_rows, 1u);
  EXPECT_NEAR(set.tracks[0].position[2].x(), 5.0 + 120 * 0.02, 1e-12);
  EXPECT_NEAR(set.tracks[0].position[2].y(), 6.0 - 40 * 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(set.tracks[0].time_s[2], 30.0 / 25.0);
  EXPECT_NE(refusal([&] { parse_tracks(vsp, "zara.vsp", options(TrackFormat::ucy_vsp, 25.0)); }).find("homography"),
            std::string::npos);
  const std::string short_file = "2\n1 - Num of control points\n1 2 3 4\n";
  EXPECT_NE(refusal([&] { parse_tracks(short_file, "z.vsp", o); }).find("ends after 1 of the 2 splines"),
            std::string::npos);
}

TEST(Tracks, SummaryCountsPeopleAtOnceAndDensity) {
  // Person 1 from 0 to 4 s, person 2 from 2 to 6 s, person 3 from 8 to 9 s (TrajNet at 1 Hz).
  const std::string text = "0 1 0 0\n4 1 4 0\n2 2 0 2\n6 2 4 2\n8 3 1 1\n9 3 2 1\n";
  const TrackSummary s = summarize_tracks(parse_tracks(text, "t.txt", options(TrackFormat::trajnet, 1.0)), 5.0);
  EXPECT_EQ(s.people, 3u);
  EXPECT_DOUBLE_EQ(s.duration_s, 9.0);
  EXPECT_EQ(s.max_simultaneous, 2u);
  EXPECT_EQ(s.bounds.min, Vec2(0, 0));
  EXPECT_EQ(s.bounds.max, Vec2(4, 2));
  ASSERT_EQ(s.density.size(), 2u);
  EXPECT_EQ(s.density[0].people, 2u);  // [0, 5): 1 and 2
  EXPECT_EQ(s.density[1].people, 2u);  // [5, 10): 2 and 3
  EXPECT_DOUBLE_EQ(s.density[1].people_per_m2, 2.0 / 8.0);
}

TEST(Tracks, TransformSwapsFlipsRotatesThenTranslates) {
  TrackTransform t;
  t.swap_xy = true;
  const Vec2 p(1.0, 2.0);
  EXPECT_EQ(apply_transform(t, p), Vec2(2, 1));
  t.flip_x = true;
  EXPECT_EQ(apply_transform(t, p), Vec2(-2, 1));
  t.flip_y = true;
  EXPECT_EQ(apply_transform(t, p), Vec2(-2, -1));
  t = TrackTransform{};
  t.rotate_deg = 90.0;
  t.translate = Vec2(10.0, 20.0);
  const Vec2 q = apply_transform(t, p);  // (1, 2) turned a quarter left is (-2, 1)
  EXPECT_NEAR(q.x(), 8.0, 1e-12);
  EXPECT_NEAR(q.y(), 21.0, 1e-12);
}

TEST(Tracks, WindowKeepsTheRowsInsideAtEpisodeTime) {
  const std::string text = "0 1 0 0\n10 1 1 0\n20 1 2 0\n30 1 3 0\n25 2 9 9\n";
  const TrackSet set = parse_tracks(text, "t.txt", options(TrackFormat::trajnet, 10.0));  // 0 to 3 s
  TrackTransform t;
  t.translate = Vec2(0.0, 5.0);
  const std::vector<ReplayTrack> window = window_tracks(set, 1.0, 2.2, t);
  ASSERT_EQ(window.size(), 1u);  // person 2 (2.5 s) is outside
  EXPECT_EQ(window[0].id, 1);
  ASSERT_EQ(window[0].time_s.size(), 2u);
  EXPECT_DOUBLE_EQ(window[0].time_s[0], 0.0);
  EXPECT_DOUBLE_EQ(window[0].time_s[1], 1.0);
  EXPECT_EQ(window[0].position[1], Vec2(2.0, 5.0));
}

TEST(Tracks, CliSummaryHasExactlyTheKeys) {
  const test::TempFolder folder("tracks_cli");
  const auto file = folder.write(
      "hotel.txt", obsmat_row(0, 1, 0, 0) + obsmat_row(10, 1, 1, 0) + obsmat_row(10, 2, 2, 2) + "20 2 ? 0 1 0 0 0\n");
  const test::CliResult r = test::run_sfgm("tracks " + file.string() + " --format eth-obsmat --frame-rate 25 --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"bounds", "density", "duration_s", "max_simultaneous", "people",
                                            "skipped_rows"}));
  EXPECT_EQ(j["people"], 2);
  EXPECT_EQ(j["skipped_rows"], 1);
  EXPECT_DOUBLE_EQ(j["duration_s"].get<double>(), 0.4);
  EXPECT_EQ(j["max_simultaneous"], 2);
  const test::CliResult bad = test::run_sfgm("tracks " + file.string() + " --format trajnet --frame-rate 25");
  EXPECT_EQ(bad.exit_code, 1);
  EXPECT_NE(bad.out.find("hotel.txt: line 1: has 8 fields, a TrajNet row has 4"), std::string::npos) << bad.out;
}

TEST(Tracks, CliReadsUcySplinesThroughTheirHomography) {
  // One spline of 2 points, 1 px = 0.5 m: (10, 0) px at frame 0 and (20, 0) px at frame 50.
  const test::TempFolder folder("tracks_cli_vsp");
  const auto vsp = folder.write("crowd.vsp", "1 - Num of splines\n2 - Num of control points\n10 0 0 0\n20 0 50 0\n");
  const auto h = folder.write("H.txt", "0.5 0 0\n0 0.5 0\n0 0 1\n");
  const test::CliResult r = test::run_sfgm("tracks " + vsp.string() +
                                           " --format ucy-vsp --frame-rate 25 --homography " + h.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["people"], 1);
  EXPECT_DOUBLE_EQ(j["duration_s"].get<double>(), 2.0);  // 50 frames at 25 Hz
  EXPECT_EQ(j["skipped_rows"], 0);
  // Pixels to metres: x from 5 to 10 m, y 0.
  EXPECT_EQ(j["bounds"]["min"], nlohmann::json::array({5.0, 0.0})) << j.dump();
  EXPECT_EQ(j["bounds"]["max"], nlohmann::json::array({10.0, 0.0})) << j.dump();
  const test::CliResult missing = test::run_sfgm("tracks " + vsp.string() + " --format ucy-vsp --frame-rate 25");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.out.find("homography"), std::string::npos) << missing.out;
}

}  // namespace
}  // namespace sfgm
