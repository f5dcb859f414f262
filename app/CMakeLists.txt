file(GLOB SFGM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM SFGM_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
# The subcommands as a library: the sfgm executable and the Python module (sfgm.evaluate,
# sfgm.train) run the very same code.
add_library(sfgm_cli STATIC ${SFGM_CLI_SOURCES})
target_link_libraries(sfgm_cli PUBLIC sfgm_core CLI11::CLI11)
add_executable(sfgm cli/main.cpp)
target_link_libraries(sfgm PRIVATE sfgm_cli)
# CLI11 2.1 is header-only with no compiled mode: every file that builds a command emits its
# own copy of CLI::App's inline code; in one unity batch it is emitted once.
if(SFGM_UNITY)
  set_target_properties(sfgm_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
endif()
install(TARGETS sfgm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The studio's headless part (no GL, GLFW or ImGui): built, and unit-tested, without the GUI too.
add_subdirectory(studio/core)
if(SFGM_BUILD_GUI)
  add_subdirectory(studio)
endif()
if(SFGM_PYTHON)
  add_subdirectory(python)
endif()
