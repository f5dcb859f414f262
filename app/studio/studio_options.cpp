#include "app/studio/studio_options.hpp"

#include <CLI/CLI.hpp>
#include <cstdint>

#include "app/cli/option_range.hpp"  // the CLI's range checks: one short line per refusal
#include "core/base/source_dir.hpp"

namespace sfgm::studio {

std::string default_scenario_path() { return (sfgm::data_dir() / "scenarios" / "test_outdoor.json").string(); }

double frame_step_s(const StudioOptions& o) {
  if (o.frame_dt_s) return *o.frame_dt_s;
  const bool scripted = !o.input_script_path.empty() || !o.screenshot_path.empty();
  return scripted && o.bench_frames == 0 ? kScriptedFrameStepS : 0.0;
}

std::optional<int> parse_options(int argc, char** argv, StudioOptions& o) {
  CLI::App app{"SFGM Studio: real-time visualiser, live learning and replay for QL-SFGM"};
  app.add_option("scenario", o.scenario_path, "Scenario file (default scenarios/test_outdoor.json)");
  app.add_option("--policy", o.policy_path, "Policy file from `sfgm train` (greedy parameters)");
  app.add_option("--seed", o.seed, "Seed of the first episode")
      ->check(cli::seed_value())
      ->each([&o](const std::string&) { o.seed_given = true; });
  app.add_option("--width", o.window_width, "Window width in pixels")->check(cli::whole_in(320, 16384));
  app.add_option("--height", o.window_height, "Window height in pixels")->check(cli::whole_in(240, 16384));
  app.add_option("--screenshot", o.screenshot_path, "Render --frames frames, write the back buffer as PNG, exit");
  app.add_option("--frames", o.frames, "Frames to render before --screenshot")->check(cli::whole_in(1, 100000));
  app.add_option("--bench-frames", o.bench_frames, "Every layer on, play, print frame-time percentiles and fps")
      ->check(cli::whole_in(1, 1000000));
  app.add_flag("--bench-profile", o.bench_profile,
               "With --bench-frames: time each phase of a frame (waits for the GPU after each)");
  app.add_option("--replay", o.replay_path, "Replay a recording of `sfgm run --record`");
  app.add_option("--frame", o.replay_frame, "Frame of the replay to show")->check(cli::whole_in(0, 100000000));
  app.add_option("--layers", o.layers, "Layers: all, none, or a list like +lrf,-forces,+zones");
  app.add_flag("--play", o.play, "Start playing");
  app.add_flag("--ghosts", o.ghosts, "Run the other parameter sources on the same trial, drawn as ghosts (G)");
  app.add_option("--info", o.info_path, "With --screenshot: write what was shown (frame, camera) as JSON");
  app.add_option("--train-episodes", o.train_episodes, "Start a live training of N episodes from the UI")
      ->check(cli::whole_in(0, 10000000));
  app.add_option("--validate-on", o.validate_on,
                 "Training: validate the greedy policy on none, training (its scenarios), tiers (scenarios/validation "
                 "and scenarios/tiers/*) or a FOLDER of scenarios, a curve per tier");
  app.add_option("--validate-per-tier", o.validate_per_tier,
                 "Training: at most K validation scenarios of each tier (7: one of each family)")
      ->check(cli::whole_in(1, 1000));
  app.add_option("--tab", o.tab, "Right panel tab to show: inspector, q-values, forces, training")
      ->check(CLI::IsMember({"inspector", "q-values", "forces", "compare", "training"}));
  app.add_flag("--no-settings", o.no_settings, "Do not read or write the settings file");
  app.add_flag("--edit", o.edit, "Start in edit mode (the scenario editor)");
  app.add_option("--input-script", o.input_script_path, "Replay mouse and key events from FILE (docs/EDITOR.md)");
  app.add_option("--autosave-period", o.autosave_period_s, "Seconds between autosaves of the edited scenario")
      ->check(cli::number_in(0.1, 86400.0))
      ->each([&o](const std::string&) { o.autosave_given = true; });
  app.add_option("--frame-dt", o.frame_dt_s,
                 "Seconds of studio time per frame (0: wall time; default 1/60 with --input-script or "
                 "--screenshot, so a scripted run plays the same on a slow machine)")
      ->check(cli::number_in(0.0, 1.0));
  app.add_option("--script-wait-limit", o.script_wait_limit_s,
                 "Wall seconds an input script's wait_* step may wait before the studio stops with an error "
                 "naming the step (default 200, under ctest's 240 s)")
      ->check(cli::number_in(0.1, 86400.0));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return std::nullopt;
}

}  // namespace sfgm::studio
