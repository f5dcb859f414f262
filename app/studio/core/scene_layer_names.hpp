#pragma once
// The studio's names for the scene layers: each on/off layer of SceneLayers (force_terms
// aside) with its key in the settings file and its name in --layers. The settings file and
// the command line walk this one list; the core's drawing knows only the members.
#include <array>

#include "core/draw/scene_draw.hpp"

namespace sfgm::studio {

struct SceneLayerField {
  const char* settings_key;
  const char* option_name;
  bool SceneLayers::*member;
};
const std::array<SceneLayerField, kSceneLayerCount>& scene_layer_fields();

}  // namespace sfgm::studio
