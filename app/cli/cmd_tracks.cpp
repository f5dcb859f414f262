// `sfgm tracks FILE --format F --frame-rate HZ [--homography H] [--json]`: a recorded track
// file's summary (core/io/tracks/track_summary.hpp), to pick the windows of a scenario.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "app/cli/commands.hpp"
#include "app/cli/option_range.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/tracks/track_summary.hpp"

namespace sfgm::cli {
namespace {

void print_track_summary(const std::string& file, const TrackSummary& s) {
  char line[200];
  std::cout << file << "\n";
  std::snprintf(line, sizeof line, "  people            %zu\n  duration_s        %.3f (%.3f to %.3f)\n", s.people,
                s.duration_s, s.start_s, s.end_s);
  std::cout << line;
  std::snprintf(line, sizeof line, "  max_simultaneous  %zu\n  bounds            [%.3f, %.3f] to [%.3f, %.3f]\n",
                s.max_simultaneous, s.bounds.min.x(), s.bounds.min.y(), s.bounds.max.x(), s.bounds.max.y());
  std::cout << line;
  std::snprintf(line, sizeof line, "  skipped_rows      %zu (rows with unknown values, left out)\n", s.skipped_rows);
  std::cout << line << "  density           time_s   people   people/m^2\n";
  for (const TrackDensity& d : s.density) {
    std::snprintf(line, sizeof line, "                    %8.1f %7zu   %.4f\n", d.time_s, d.people, d.people_per_m2);
    std::cout << line;
  }
}

}  // namespace

void add_tracks_command(CLI::App& app) {
  struct Options {
    std::string file, format, homography;
    double frame_rate_hz = 0.0;
    double density_step_s = 10.0;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("tracks",
                                 "Summarise a recorded pedestrian track file (ETH/BIWI obsmat, TrajNet, "
                                 "UCY .vsp): people, duration, crowding, bounds, density over time");
  cmd->add_option("file", o->file, "Track file")->required();
  cmd->add_option("--format", o->format, "eth-obsmat, trajnet or ucy-vsp")
      ->required()
      ->check(CLI::IsMember({"eth-obsmat", "trajnet", "ucy-vsp"}));
  cmd->add_option("--frame-rate", o->frame_rate_hz,
                  "Video frames per second: time = frame / rate (15 for seq_eth, 25 for seq_hotel and UCY)")
      ->required()
      ->check(number_in(0.001, 1000.0));
  cmd->add_option("--homography", o->homography, "ucy-vsp: the 3x3 pixel-to-metre file (H.txt)");
  cmd->add_option("--density-step", o->density_step_s, "Seconds per density bin")->check(number_in(0.1, 3600.0));
  cmd->add_flag("--json", o->json,
                "Print JSON (keys people, duration_s, max_simultaneous, bounds, density, "
                "skipped_rows)");
  cmd->callback([o] {
    TrackReadOptions read;
    read.format = *track_format_from_name(o->format);
    read.frame_rate_hz = o->frame_rate_hz;
    if (!o->homography.empty()) read.homography = load_homography(o->homography);
    if (read.format != TrackFormat::ucy_vsp && read.homography)
      throw FileError(o->homography, "--homography is for ucy-vsp files only (the other formats are in metres)");
    const TrackSummary summary = summarize_tracks(load_tracks(o->file, read), o->density_step_s);
    if (o->json)
      std::cout << summary_json(summary).dump(2) << "\n";
    else
      print_track_summary(o->file, summary);
  });
}

}  // namespace sfgm::cli
