file(GLOB SFGM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(sfgm ${SFGM_CLI_SOURCES})
target_link_libraries(sfgm PRIVATE sfgm_core CLI11::CLI11)
install(TARGETS sfgm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(SFGM_BUILD_GUI)
  add_subdirectory(studio)
endif()
