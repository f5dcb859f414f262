# GUI tests: the studio runs in a real window (under xvfb-run when DISPLAY is unset, with
# Mesa llvmpipe), writes screenshots and --info files, and gui_check verifies them.
add_executable(gui_check gui_check.cpp)
target_link_libraries(gui_check PRIVATE sfgm_core PkgConfig::STB)
get_target_property(SFGM_STB_INCLUDES PkgConfig::STB INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(gui_check SYSTEM PRIVATE ${SFGM_STB_INCLUDES})
set_target_properties(gui_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

set(GUI_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${GUI_OUT})
set(X ${CMAKE_CURRENT_SOURCE_DIR}/run_under_x.sh)
set(STUDIO $<TARGET_FILE:sfgm-studio>)
set(CHECK $<TARGET_FILE:gui_check>)
set(SCENARIOS ${PROJECT_SOURCE_DIR}/scenarios)

function(sfgm_gui_test name script)
  add_test(NAME ${name} COMMAND sh -ec "${script}")
  set_tests_properties(${name} PROPERTIES TIMEOUT 240 LABELS gui
                       ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config")
endfunction()

# Each test scenario: a screenshot after playing a few frames, checked for size, background,
# the robot's colour at the robot and the LRF layer's colour around it.
foreach(scenario test_indoor test_outdoor test_narrow)
  sfgm_gui_test(gui_screenshot_${scenario}
    "${X} ${STUDIO} ${SCENARIOS}/${scenario}.json --no-settings --play --frames 20 --screenshot ${GUI_OUT}/${scenario}.png --info ${GUI_OUT}/${scenario}.json && ${CHECK} screenshot ${GUI_OUT}/${scenario}.png ${GUI_OUT}/${scenario}.json")
endforeach()

# A layer toggled through the app's own --layers: the pixels near the robot change.
sfgm_gui_test(gui_layer_toggle
  "${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --frames 3 --layers +lrf --screenshot ${GUI_OUT}/lrf_on.png --info ${GUI_OUT}/lrf_on.json && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --frames 3 --layers -lrf --screenshot ${GUI_OUT}/lrf_off.png --info ${GUI_OUT}/lrf_off.json && ${CHECK} differ ${GUI_OUT}/lrf_on.png ${GUI_OUT}/lrf_off.png ${GUI_OUT}/lrf_on.json")

# Replay of a recording (written with write_trajectory): the frame shown is the one asked for.
sfgm_gui_test(gui_replay_frame
  "${CHECK} record ${SCENARIOS}/test_outdoor.json ${GUI_OUT}/replay.jsonl 7 && ${X} ${STUDIO} --no-settings --replay ${GUI_OUT}/replay.jsonl --frame 25 --layers -lrf,-forces --frames 3 --screenshot ${GUI_OUT}/replay.png --info ${GUI_OUT}/replay.json && ${CHECK} replay ${GUI_OUT}/replay.png ${GUI_OUT}/replay.json ${GUI_OUT}/replay.jsonl 25")

# A live training of 3 episodes started from the UI thread fills the plot data.
sfgm_gui_test(gui_live_training
  "${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --train-episodes 3 --frames 2 --screenshot ${GUI_OUT}/training.png --info ${GUI_OUT}/training.json && ${CHECK} training ${GUI_OUT}/training.json 3")

# The benchmark runs and ends with its fps line (the 60 fps target is measured by hand).
sfgm_gui_test(gui_bench_smoke "${X} ${STUDIO} --no-settings --bench-frames 30 | tail -n 1 | grep -E '^fps [0-9.]+$'")
