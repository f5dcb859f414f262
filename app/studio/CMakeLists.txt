# sfgm-studio: the ImGui visualiser. Links the core, the renderer, ImGui (with its GLFW and
# OpenGL 3 backends, compiled into Debian's libimgui.a), GLFW, stb and cgif.
file(GLOB SFGM_STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(sfgm-studio ${SFGM_STUDIO_SOURCES})
# C++20 for the studio's own files: the action table's rows are designated initialisers
# (studio_actions.cpp, studio_tools.cpp), which name each field they set instead of ten positional arguments.
set_target_properties(sfgm-studio PROPERTIES CXX_STANDARD 20)
# A designated initialiser leaves the fields it does not name at their defaults on purpose;
# GCC 12 still warns of them as if they were forgotten positional ones (GCC 13 no longer does).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/studio_actions.cpp ${CMAKE_CURRENT_SOURCE_DIR}/studio_tools.cpp
                            PROPERTIES COMPILE_OPTIONS
                            -Wno-missing-field-initializers)
# GCC 12 in C++20 mode reports std::string moves inlined from the precompiled header as
# out-of-bounds copies (-Warray-bounds, -Wstringop-overflow and -overread, -Wrestrict: known false positives of
# that release, e.g. a notice("...") in edit_panels.cpp); CI builds with warnings as errors.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(sfgm-studio PRIVATE -Wno-array-bounds -Wno-stringop-overflow -Wno-stringop-overread -Wno-restrict)
endif()
target_link_libraries(sfgm-studio PRIVATE sfgm_studio_core sfgm_core sfgm_render sfgm_editor PkgConfig::IMGUI PkgConfig::STB
                      PkgConfig::CGIF glfw OpenGL::GL CLI11::CLI11 Threads::Threads ${CMAKE_DL_LIBS})
# ImGui's headers are third-party: keep their warnings out of ours.
get_target_property(SFGM_IMGUI_INCLUDES PkgConfig::IMGUI INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(sfgm-studio SYSTEM PRIVATE ${SFGM_IMGUI_INCLUDES})
sfgm_precompile(sfgm-studio ${SFGM_PCH_STD} <imgui.h> <Eigen/Core> <nlohmann/json.hpp>)
install(TARGETS sfgm-studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
