file(GLOB SFGM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(sfgm ${SFGM_CLI_SOURCES})
target_link_libraries(sfgm PRIVATE sfgm_core CLI11::CLI11)
# CLI11 2.1 is header-only with no compiled mode: every file that builds a command emits its
# own copy of CLI::App's inline code; in one unity batch it is emitted once.
if(SFGM_UNITY)
  set_target_properties(sfgm PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
endif()
install(TARGETS sfgm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(SFGM_BUILD_GUI)
  add_subdirectory(studio)
endif()
