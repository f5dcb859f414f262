# sfgm_studio_core: the studio's units that know neither GL, GLFW nor ImGui (the step
# controller, the live episode, the training worker, settings, input scripts, the key queue,
# label placement, plot axes, ghost runs, replays, the --info frame report ...). sfgm-studio
# links it with its GL and ImGui side; tests/studio unit-tests it headless.
file(GLOB SFGM_STUDIO_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sfgm_studio_core STATIC ${SFGM_STUDIO_CORE_SOURCES})
target_include_directories(sfgm_studio_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sfgm_studio_core PUBLIC sfgm_core Threads::Threads)
sfgm_precompile(sfgm_studio_core ${SFGM_PCH_STD} <Eigen/Core> <nlohmann/json.hpp>)
