#include "app/studio/core/scene_layer_names.hpp"

namespace sfgm::studio {

const std::array<SceneLayerField, kSceneLayerCount>& scene_layer_fields() {
  static constexpr std::array<SceneLayerField, kSceneLayerCount> kFields{{
      {"obstacles", "obstacles", &SceneLayers::obstacles},
      {"goal", "goal", &SceneLayers::goal},
      {"robot", "robot", &SceneLayers::robot},
      {"partner", "partner", &SceneLayers::partner},
      {"people", "people", &SceneLayers::people},
      {"routes", "routes", &SceneLayers::routes},
      {"lrf", "lrf", &SceneLayers::lrf},
      {"forces", "forces", &SceneLayers::forces},
      {"proxemics", "proxemics", &SceneLayers::proxemics},
      {"interaction_ellipse", "ellipse", &SceneLayers::interaction_ellipse},
      {"state_zones", "zones", &SceneLayers::state_zones},
      {"trails", "trails", &SceneLayers::trails},
      {"path", "path", &SceneLayers::path},
      {"people_forces", "people-forces", &SceneLayers::people_forces},
  }};
  return kFields;
}

}  // namespace sfgm::studio
