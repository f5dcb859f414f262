cmake_minimum_required(VERSION 3.20)
project(sfgm_studio VERSION 0.1.0 LANGUAGES CXX)

# Layers are enforced by the link graph: sfgm_core knows nothing of GL, GLFW or ImGui;
# the CLI and the core tests link sfgm_core only.
option(SFGM_BUILD_GUI "Build sfgm-studio and the GUI libraries (needs ImGui, GLFW, OpenGL)" ON)
option(SFGM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SFGM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SFGM_FUZZ "Also build the libFuzzer targets of tests/fuzz (clang; implies SFGM_SANITIZE)" OFF)
option(SFGM_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
option(SFGM_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(SFGM_UNITY "Compile the json-heavy core directories and the CLI in unity batches (quicker clean builds)" ON)
# The Python module `sfgm` (app/python): AUTO builds it when Python 3, pybind11 and numpy are found.
set(SFGM_BUILD_PYTHON AUTO CACHE STRING "Build the sfgm Python module: AUTO (when pybind11 and numpy are found), ON or OFF")
option(SFGM_PCH "Precompile the heavy third-party headers (Eigen, nlohmann-json, GoogleTest, ImGui) per target" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
                    -Wcast-align -Woverloaded-virtual -Wnull-dereference)
# Determinism across machines of this kind: no fused multiply-add contraction surprises.
add_compile_options(-ffp-contract=off)
if(SFGM_WERROR)
  add_compile_options(-Werror)
endif()
if(SFGM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SFGM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(SFGM_SANITIZE ON)
  # Coverage for libFuzzer in every object; only the fuzz targets link its main().
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(SFGM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Precompiled headers (quicker clean builds, as .ci/run's are): Eigen's Core (every core type
# holds a Vec2), nlohmann-json and GoogleTest cost 2-4 s of parsing in each file that includes
# them, before any of our code; precompiled, each target parses them once. A ccache build gains
# little from them and ccache caches an object built with one only with
# sloppiness=pch_defines,time_macros, so a build through ccache (the worktrees' build.sh) goes
# without. SFGM_PCH=OFF compiles every file with its own includes only.
if(SFGM_PCH AND CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
  message(STATUS "SFGM_PCH off under ccache")
  set(SFGM_PCH OFF)
endif()
# sfgm_precompile(target header...): those headers precompiled for the target's own files.
function(sfgm_precompile target)
  if(SFGM_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()
# The standard headers nearly every file of ours includes.
set(SFGM_PCH_STD <algorithm> <array> <cmath> <cstdint> <filesystem> <functional> <map> <memory> <optional>
                 <string> <vector>)

find_package(box2d 2.4.1 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# pagmo2 (Debian libpagmo-dev): CMA-ES and the genetic algorithm of the tuned baseline.
find_package(Pagmo REQUIRED)

include(cmake/python.cmake)  # sets SFGM_PYTHON (the module is built) from SFGM_BUILD_PYTHON

if(SFGM_BUILD_GUI)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(CGIF REQUIRED IMPORTED_TARGET cgif)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  find_package(glfw3 3.3 REQUIRED)
  find_package(OpenGL REQUIRED)
endif()

add_subdirectory(core)
add_subdirectory(editor)  # no GL, no ImGui: builds and is tested headless too
if(SFGM_BUILD_GUI)
  add_subdirectory(render)
endif()
add_subdirectory(app)

# `cmake --install build --prefix P`: binaries in P/bin, the shipped data in P/share/sfgm
# (found by core/base/source_dir.hpp's data_dir() relative to the binary), docs in
# P/share/doc/sfgm.
include(GNUInstallDirs)
install(DIRECTORY scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/sfgm)
install(FILES assets/ql-sfgm.policy assets/ql-sfgm.policy.curve.csv assets/ql-sfgm.policy.curve.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/sfgm/assets)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/sfgm)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/sfgm)

if(SFGM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
