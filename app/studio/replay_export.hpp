#pragma once
// File > Export replay (studio_export.cpp): what the export draws, frozen when it starts, its
// offscreen target and the job that encodes its frames on a worker thread.
#include <cstddef>
#include <memory>
#include <vector>

#include "app/studio/core/ghost_runs.hpp"
#include "app/studio/export_job.hpp"
#include "app/studio/panels.hpp"
#include "render/camera.hpp"
#include "render/offscreen_target.hpp"

namespace sfgm::studio {

// What a replay export draws, frozen when it starts (the episode, the camera, the layers),
// so the video is the same whatever the user does meanwhile.
struct ReplayExport {
  std::unique_ptr<ExportJob> job;
  std::unique_ptr<render::OffscreenTarget> target;
  Scenario scenario;
  Trajectory trajectory;
  std::vector<Vec2> global_path;
  bool has_global_path = false;
  render::Camera camera;
  SceneLayers layers;
  SceneView view;
  OverlayOptions overlays;
  std::vector<GhostCopy> ghosts;  // the side-by-side ghosts shown when it started
  std::size_t stride = 1;
  float fb_scale = 1.0f;
};

}  // namespace sfgm::studio
