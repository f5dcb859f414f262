include(GoogleTest)
# One executable per test file, so a module's tests build and run on their own.
file(GLOB SFGM_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/test_*.cpp)
# The tests share one precompiled header (GoogleTest, Eigen, json), built with the first of them:
# they all have the same flags and definitions, as REUSE_FROM needs.
set(SFGM_TEST_PCH_OWNER "")
foreach(source ${SFGM_CORE_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE sfgm_core GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SFGM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                             SFGM_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  if(SFGM_PCH AND SFGM_TEST_PCH_OWNER)
    target_precompile_headers(${name} REUSE_FROM ${SFGM_TEST_PCH_OWNER})
  elseif(SFGM_PCH)
    target_precompile_headers(${name} PRIVATE ${SFGM_PCH_STD} <gtest/gtest.h> <Eigen/Core> <nlohmann/json.hpp>)
    set(SFGM_TEST_PCH_OWNER ${name})
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  add_dependencies(${name} sfgm)  # end-to-end tests run the CLI
endforeach()

if(SFGM_BUILD_GUI)
  add_subdirectory(gui)
endif()
# The editor's model: no GL, so headless builds test it too.
add_subdirectory(editor)
# Headless units of the studio (the file browser's listing).
add_subdirectory(studio)

if(SFGM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(sfgm_benchmarks ${CMAKE_CURRENT_SOURCE_DIR}/bench/core_benchmarks.cpp)
  target_link_libraries(sfgm_benchmarks PRIVATE sfgm_core benchmark::benchmark)
  set_target_properties(sfgm_benchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # Smoke run only: the figures are read by people, not asserted.
  add_test(NAME benchmarks_smoke COMMAND sfgm_benchmarks --benchmark_min_time=0.01)
endif()
if(SFGM_FUZZ)
  add_subdirectory(fuzz)
endif()

# Two identical trainings and evaluations write byte-identical files (scripts/regenerate runs
# the full-length version against the shipped files).
add_test(NAME reproducible_outputs
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/reproducible.sh $<TARGET_FILE:sfgm> ${PROJECT_SOURCE_DIR})
set_tests_properties(reproducible_outputs PROPERTIES TIMEOUT 300)

# No function of 100 lines or more in core, app, editor or render (Universal Ctags' lengths).
add_test(NAME function_lengths COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/function_lengths.sh ${PROJECT_SOURCE_DIR})

# train and evaluate refuse an unusable --out or a bad --validate-on file before any work.
add_test(NAME plan_before_work
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/plan_before_work.sh $<TARGET_FILE:sfgm> ${PROJECT_SOURCE_DIR})
set_tests_properties(plan_before_work PROPERTIES TIMEOUT 300)

# Killed writers' temporaries are removed by the next run; no training outlives its parent.
add_test(NAME leftovers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/leftovers.sh $<TARGET_FILE:sfgm> ${PROJECT_SOURCE_DIR})
set_tests_properties(leftovers PROPERTIES TIMEOUT 120)

# An installed copy runs from another directory (data found relative to the binaries).
if(SFGM_BUILD_GUI)
  set(SFGM_RUN_UNDER_X ${CMAKE_CURRENT_SOURCE_DIR}/gui/run_under_x.sh)
endif()
add_test(NAME installed_copy COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/installed.sh ${CMAKE_BINARY_DIR} ${SFGM_RUN_UNDER_X})
set_tests_properties(installed_copy PROPERTIES TIMEOUT 300)

# Behaviour checks: drawn scenarios with what the shipped policy and the fixed mid levels must do
# there (scenarios/behaviour, docs/SCENARIO.md "Behaviour checks").
add_test(NAME behaviour_t_junction_office
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/behaviour/t_junction_office.sh $<TARGET_FILE:sfgm> ${PROJECT_SOURCE_DIR})

# No header outside core/sim reaches Box2D.
add_test(NAME box2d_free_headers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/box2d_free_headers.sh ${CMAKE_CXX_COMPILER}
                                         ${PROJECT_SOURCE_DIR})

# The layers of core: no folder of core includes one above it (docs/ARCHITECTURE.md).
add_test(NAME core_layers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/core_layers.sh ${PROJECT_SOURCE_DIR})

# The studio's headless library includes no GL, GLFW or ImGui (docs/ARCHITECTURE.md).
add_test(NAME studio_core_headless COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/studio_core_headless.sh ${PROJECT_SOURCE_DIR})

# The Python module (app/python), with pytest, against Debian's python3 the module was built for.
if(SFGM_PYTHON)
  foreach(suite env sweep)
    add_test(NAME python_${suite}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${suite}.py)
    set_tests_properties(python_${suite} PROPERTIES TIMEOUT 300
                         ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SFGM_BIN=$<TARGET_FILE:sfgm>")
  endforeach()
endif()
