file(GLOB SFGM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(sfgm ${SFGM_CLI_SOURCES})
target_link_libraries(sfgm PRIVATE sfgm_core CLI11::CLI11)

if(SFGM_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/studio/CMakeLists.txt)
  add_subdirectory(studio)
endif()
