#include "app/cli/generate_recorded.hpp"

#include <filesystem>
#include <iostream>
#include <utility>
#include <vector>

#include "core/gen/recorded_episodes.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/output_path.hpp"
#include "core/io/output_set.hpp"
#include "core/io/scenario_io.hpp"

namespace sfgm::cli {
namespace {

// The data set's obstacles: a JSON list of segments [[[x1, y1], [x2, y2]], ...] in metres.
std::vector<std::pair<Vec2, Vec2>> read_walls(const std::string& file) {
  JsonReader r(file);
  const std::optional<nlohmann::json> root = r.parse(read_text_file(file, 16u << 20));
  std::vector<std::pair<Vec2, Vec2>> walls;
  const nlohmann::json::json_pointer at;
  if (root && !root->is_array()) r.error(at, "expected a list of segments [[[x1, y1], [x2, y2]], ...]");
  if (root && root->is_array()) {
    for (std::size_t i = 0; i < root->size(); ++i) {
      const nlohmann::json& segment = (*root)[i];
      if (!segment.is_array() || segment.size() != 2) {
        r.error(at / i, "expected a segment [[x1, y1], [x2, y2]], got " + describe_json(segment));
        continue;
      }
      const auto a = r.vec2(segment[0], at / i / 0), b = r.vec2(segment[1], at / i / 1);
      if (a && b) walls.push_back({*a, *b});
    }
  }
  r.throw_if_any();
  return walls;
}

// The file's copy beside the scenarios, refused (unless overwrite) over another file's.
std::pair<std::filesystem::path, std::string> copy_beside(const std::filesystem::path& from,
                                                          const std::filesystem::path& to, bool overwrite) {
  const std::string text = read_file(from);
  if (holds_other(to, text) && !overwrite)
    throw FileError(to.string(), "exists and holds another file than " + from.string() +
                                     "; nothing was written: give --overwrite to replace it, or another --out");
  return {to, text};
}

}  // namespace

void prepare_output_directory(const std::string& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  check_not_dangling(out);
  if (fs::exists(out, ec) && !fs::is_directory(out, ec))
    throw FileError(out, "cannot be used as the output directory: it exists and is not a directory");
  fs::create_directories(out, ec);
  if (!fs::is_directory(out))
    throw FileError(out, "cannot be used as the output directory" + (ec ? ": " + ec.message() : std::string()));
}

bool holds_other(const std::filesystem::path& file, const std::string& text) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw FileError(file.string(),
                    "is a directory, not a file this command can write; nothing was written: "
                    "remove it or give another --out");
  return std::filesystem::exists(file, ec) && read_file(file) != text;
}

void generate_recorded_files(const RecordedOptions& o, int count, std::uint64_t seed, const std::string& out,
                             bool overwrite) {
  if (o.tracks.empty()) throw FileError("sfgm generate recorded", "--tracks FILE is required");
  const std::optional<TrackFormat> format = track_format_from_name(o.format);
  if (!format) throw FileError(o.tracks, std::string("--format must be ") + kTrackFormatNames);
  if (!(o.frame_rate_hz > 0.0))
    throw FileError(o.tracks,
                    "--frame-rate HZ is required (15 for seq_eth, 25 for "
                    "seq_hotel and UCY)");
  RecordedRequest request;
  TrackReadOptions read;
  read.format = *format;
  read.frame_rate_hz = o.frame_rate_hz;
  if (!o.homography.empty()) read.homography = load_homography(o.homography);
  request.tracks = load_tracks(o.tracks, read);
  request.track_file = std::filesystem::path(o.tracks).filename().string();
  request.format = *format;
  request.frame_rate_hz = o.frame_rate_hz;
  if (!o.homography.empty()) request.homography = std::filesystem::path(o.homography).filename().string();
  if (!o.walls.empty()) request.walls = read_walls(o.walls);
  request.window_s = o.window_s;
  const std::vector<Scenario> scenarios = generate_recorded_set(request, count, seed);
  // Everything is made and compared first, then written as one output set
  // (core/io/output_set.hpp): a kill leaves the old files or all the new ones.
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  files.push_back(copy_beside(o.tracks, std::filesystem::path(out) / request.track_file, overwrite));
  if (!o.homography.empty())
    files.push_back(copy_beside(o.homography, std::filesystem::path(out) / request.homography, overwrite));
  for (const Scenario& s : scenarios) {
    const std::filesystem::path file = std::filesystem::path(out) / (s.name + ".json");
    std::string text = scenario_text(s);
    if (holds_other(file, text) && !overwrite)
      throw FileError(file.string(),
                      "exists and holds another scenario than this command makes; give --overwrite "
                      "to replace it, or another --out");
    files.emplace_back(file, std::move(text));
  }
  std::vector<std::filesystem::path> targets;
  for (const auto& file_text : files) targets.push_back(file_text.first);
  OutputFiles set(targets);
  for (const auto& [file, text] : files) set.write(file, text);
  set.commit();
  for (std::size_t i = files.size() - scenarios.size(); i < files.size(); ++i) {
    load_scenario(files[i].first);  // throws on anything the loader would refuse, the track file read
    std::cout << files[i].first.string() << "\n";
  }
}

}  // namespace sfgm::cli
