include(GoogleTest)
# One executable per test file, so a module's tests build and run on their own.
file(GLOB SFGM_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/test_*.cpp)
foreach(source ${SFGM_CORE_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE sfgm_core GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SFGM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                             SFGM_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  add_dependencies(${name} sfgm)  # end-to-end tests run the CLI
endforeach()

if(SFGM_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
# The editor's model (needs the GUI build, which adds sfgm_editor).
if(TARGET sfgm_editor)
  add_subdirectory(editor)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()

# test_scenario_io runs `sfgm validate`, so the CLI must be built first.
if(TARGET test_scenario_io AND TARGET sfgm)
  add_dependencies(test_scenario_io sfgm)
endif()

find_package(benchmark REQUIRED)
add_executable(sfgm_benchmarks ${CMAKE_CURRENT_SOURCE_DIR}/bench/core_benchmarks.cpp)
target_link_libraries(sfgm_benchmarks PRIVATE sfgm_core benchmark::benchmark)
set_target_properties(sfgm_benchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
# Smoke run only: the figures are read by people, not asserted.
add_test(NAME benchmarks_smoke COMMAND sfgm_benchmarks --benchmark_min_time=0.01)
