# Headless unit tests of the studio's core (app/studio/core, the library sfgm_studio_core: no
# GL, GLFW or ImGui), built without the GUI too.
function(sfgm_studio_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE sfgm_studio_core GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
endfunction()
foreach(name test_file_browser test_plot_axes test_live_hand test_label_placer test_frame_clock test_input_script
             test_key_queue test_frame_report test_drag_controller test_viewer_tools test_validation_set)
  sfgm_studio_test(${name})
endforeach()
