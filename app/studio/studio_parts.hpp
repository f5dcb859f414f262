#pragma once
// The smaller parts the studio (studio_app.hpp) keeps, each a group of state with one job:
// the viewport's drawing, the session's files and episodes, the modal prompts, the panels'
// transient layout.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/core/agent_pin.hpp"
#include "app/studio/core/frame_jump.hpp"
#include "app/studio/core/global_path_cache.hpp"
#include "app/studio/core/replay.hpp"
#include "app/studio/core/ruler.hpp"
#include "app/studio/panels.hpp"
#include "editor/autosave_slot.hpp"
#include "render/batch_renderer.hpp"
#include "render/camera.hpp"

struct ImDrawList;

namespace sfgm::studio {

// How the viewport is drawn: the batched renderer, the colours, the last scene's statistics
// (--bench-frames), and the viewport's overlays, drawn into a list of their own and rendered
// into the scene's cache with it (so unchanged labels cost nothing either); `overlay_key`
// tells whether they changed.
struct ViewportDrawing {
  std::unique_ptr<render::BatchRenderer> renderer;
  ScenePalette palette;
  render::RenderStats stats;
  std::unique_ptr<ImDrawList> overlay;
  std::vector<unsigned char> overlay_key;
};

// The session's files and episodes besides the live one.
struct StudioSession {
  // This studio's lock on the autosave file: before the edit mode that writes it, so it
  // outlives it. Only a studio that autosaves takes one (--no-settings touches nothing).
  std::unique_ptr<editor::AutosaveSlot> autosave_slot;
  std::string scenario_path;  // empty: not from a scenario file (a recording's, a new one)
  std::string replay_name;    // the recording opened last
  bool live_archived = false;
  bool auto_restart = false;
  std::vector<SessionEpisode> episodes;
  mutable GlobalPathCache path_cache;  // recordings' and training's global paths
};

// The unsaved-training prompt: asked on quitting or on starting a new training over it.
enum class UnsavedAsk { none, quit, new_training };

// The modal prompts: the file browser, and the unsaved-training question.
struct Dialogs {
  PathPrompt path;
  UnsavedAsk unsaved = UnsavedAsk::none;
  bool training_quit_confirmed = false;
  std::array<char, 512> quit_policy_path{};
};

// The panels' transient state (not saved): the sections opened from the icon strips, the tab
// asked for by --tab, the UI scale, the notice shown and the menu's Escape.
struct PanelState {
  int compact_left = -1, compact_right = -1;  // the section opened from an icon strip (-1: none)
  std::string select_tab;                     // from --tab, applied once
  float ui_scale = 1.0f;
  bool escape_closes_menu = false;
  std::string notice;
  double notice_until_s = 0.0;
};

// The viewer's tools: the agent pinned in the Inspector (a click on it), the ruler, the typed
// frame jump of the timeline.
struct ViewerTools {
  std::optional<AgentPin> pin;
  ViewportClick click;
  Ruler ruler;
  FrameJumpField jump;
};

}  // namespace sfgm::studio
