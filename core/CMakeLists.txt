# The headless simulation library. Never add a GUI dependency here.
file(GLOB_RECURSE SFGM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# learn/pagmo_module is not part of the library: it is the module the library loads.
list(FILTER SFGM_CORE_SOURCES EXCLUDE REGEX "/learn/pagmo_module/")
add_subdirectory(learn/pagmo_module)
add_library(sfgm_core STATIC ${SFGM_CORE_SOURCES})
target_include_directories(sfgm_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sfgm_core PUBLIC box2d::box2d Eigen3::Eigen nlohmann_json::nlohmann_json
                      Threads::Threads)
# pagmo is not linked: its searches are a module loaded only when a tuning runs.
target_link_libraries(sfgm_core PRIVATE ${CMAKE_DL_LIBS})
sfgm_precompile(sfgm_core ${SFGM_PCH_STD} <Eigen/Core> <nlohmann/json.hpp>)
add_dependencies(sfgm_core sfgm_pagmo_tuning)
# Only source_dir.cpp sees the path, so the other objects do not depend on where the tree is.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/base/source_dir.cpp PROPERTIES
                            COMPILE_DEFINITIONS SFGM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Quicker clean builds (.ci/run builds the core twice, gcc and clang): most of a json-reading
# file's compile time is emitting nlohmann-json's templates, once per file. Compiled in unity
# batches per directory, the reading and writing files of io/, report/ and learn/ emit them
# once per batch instead. SFGM_UNITY=OFF compiles every file alone.
if(SFGM_UNITY)
  foreach(dir io report learn)
    file(GLOB batch CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    set_source_files_properties(${batch} PROPERTIES UNITY_GROUP ${dir})
  endforeach()
  set_target_properties(sfgm_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
endif()
