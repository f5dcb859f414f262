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

# The scenario editor (docs/EDITOR.md), driven through the app's input path by
# --input-script: mouse and keys reach ImGui as real input does.
add_executable(editor_check editor_check.cpp)
target_link_libraries(editor_check PRIVATE sfgm_core)
set_target_properties(editor_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
set(EDITOR_CHECK $<TARGET_FILE:editor_check>)
set(SFGM_CLI $<TARGET_FILE:sfgm>)
configure_file(editor_draw.script.in ${GUI_OUT}/editor_draw.script @ONLY)
set(ED ${CMAKE_CURRENT_SOURCE_DIR})

# Draw a rectangle, a polygon and a route, undo, redo, save as: the JSON holds the shapes at
# the drawn coordinates and `sfgm validate` accepts it.
sfgm_gui_test(gui_editor_draw
  "rm -f ${GUI_OUT}/editor_drawn.json && ${X} ${STUDIO} --no-settings --edit --input-script ${GUI_OUT}/editor_draw.script && ${EDITOR_CHECK} drawn ${GUI_OUT}/editor_drawn.json && ${SFGM_CLI} validate ${GUI_OUT}/editor_drawn.json")

# An unsaved change survives a crash through the autosave: edit, autosave, crash (exit 70
# without clean-up), restart, restore, save; a clean exit then removes the autosave.
set(AUTOSAVE_CONFIG ${CMAKE_CURRENT_BINARY_DIR}/config_autosave)
sfgm_gui_test(gui_editor_autosave
  "rm -rf ${AUTOSAVE_CONFIG} && cp ${SCENARIOS}/test_indoor.json ${GUI_OUT}/autosave_base.json && export XDG_CONFIG_HOME=${AUTOSAVE_CONFIG} && { ${X} ${STUDIO} ${GUI_OUT}/autosave_base.json --no-settings --autosave-period 0.5 --edit --input-script ${ED}/editor_autosave_crash.script || test $? -eq 70; } && test -f ${AUTOSAVE_CONFIG}/sfgm-studio/autosave.json && ${X} ${STUDIO} ${GUI_OUT}/autosave_base.json --no-settings --autosave-period 0.5 --input-script ${ED}/editor_autosave_restore.script && ${EDITOR_CHECK} circle ${GUI_OUT}/autosave_base.json 3 2 0.5 && ${EDITOR_CHECK} absent ${AUTOSAVE_CONFIG}/sfgm-studio/autosave.json")

# Settings survive a crash: a layer turned off is in the settings file before the studio dies.
set(SETTINGS_CONFIG ${CMAKE_CURRENT_BINARY_DIR}/config_settings)
sfgm_gui_test(gui_settings_saved_while_running
  "rm -rf ${SETTINGS_CONFIG} && export XDG_CONFIG_HOME=${SETTINGS_CONFIG} && { ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --input-script ${ED}/settings_persist_crash.script || test $? -eq 70; } && grep -q '\"lrf\": false' ${SETTINGS_CONFIG}/sfgm-studio/settings.json")

# Continue from an earlier frame (B): eight steps, three back, branch; the live episode is then
# exactly the five-step one (same frame count, same robot pose, same time).
sfgm_gui_test(gui_branch
  "${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${ED}/branch_steps.script --frames 40 --screenshot ${GUI_OUT}/branch_a.png --info ${GUI_OUT}/branch_a.json && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${ED}/branch_back.script --frames 60 --screenshot ${GUI_OUT}/branch_b.png --info ${GUI_OUT}/branch_b.json && ${CHECK} same_frame ${GUI_OUT}/branch_a.json ${GUI_OUT}/branch_b.json 5")

# The F1 help is generated from the action table: in simulate mode it lists E and B and the
# layer keys; in edit mode the editor's keys (B is the box tool there) and not the simulation's.
sfgm_gui_test(gui_help_matches_keys
  "${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${ED}/help_keys.script --frames 12 --screenshot ${GUI_OUT}/help_sim.png --info ${GUI_OUT}/help_sim.json && ${CHECK} info ${GUI_OUT}/help_sim.json help:E=Edit help:B=Continue help:Space=Play help:1=Force help:Ctrl+O=Open 'help:V=Camera follows the robot' 'help:P=Switch between the policy and the fixed' 'help:Left drag on a person or the partner=drag to perturb' nohelp:Ctrl+Z=undo && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${ED}/help_keys_edit.script --frames 14 --screenshot ${GUI_OUT}/help_edit.png --info ${GUI_OUT}/help_edit.json && ${CHECK} info ${GUI_OUT}/help_edit.json help:B=box help:Ctrl+Z=undo help:E=Edit help:F1=Keyboard nohelp:B=Continue nohelp:Space=Play")

# Short key taps are not dropped: five Right presses and releases within one frame step five times.
sfgm_gui_test(gui_short_key_taps
  "${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${ED}/key_taps.script --frames 12 --screenshot ${GUI_OUT}/taps.png --info ${GUI_OUT}/taps.json && ${CHECK} info ${GUI_OUT}/taps.json /frame_index=5 /paused=true")

# Closing the window after a training asks Save / Discard / Cancel; "Save and quit" writes
# the policy (before, the window closed and the training was lost).
sfgm_gui_test(gui_training_close_asks
  "cd ${GUI_OUT} && rm -f studio.policy quit_prompt.png && ${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --train-episodes 3 --input-script ${ED}/quit_training.script && test -f quit_prompt.png && test -s studio.policy && head -c 12 studio.policy | grep -q SFGM-POLICY")

# A replay is whole: the title names the recording, the live episode is the recorded scenario
# (not the default one), B continues the recording from the frame shown and E edits the
# recorded scenario.
sfgm_gui_test(gui_replay_is_whole
  "${CHECK} record ${SCENARIOS}/test_indoor.json ${GUI_OUT}/whole.jsonl 5 && ${X} ${STUDIO} --no-settings --replay ${GUI_OUT}/whole.jsonl --frame 25 --frames 3 --screenshot ${GUI_OUT}/whole_a.png --info ${GUI_OUT}/whole_a.json && ${CHECK} info ${GUI_OUT}/whole_a.json /title~whole.jsonl /live_scenario~indoor /source=\\\"episode\\\" && ${X} ${STUDIO} --no-settings --replay ${GUI_OUT}/whole.jsonl --frame 25 --input-script ${ED}/replay_branch.script --frames 10 --screenshot ${GUI_OUT}/whole_b.png --info ${GUI_OUT}/whole_b.json && ${CHECK} info ${GUI_OUT}/whole_b.json /source=\\\"live\\\" /live_scenario~indoor /frame_index=25 /live_seed=5 && ${X} ${STUDIO} --no-settings --replay ${GUI_OUT}/whole.jsonl --input-script ${ED}/replay_edit.script --frames 10 --screenshot ${GUI_OUT}/whole_e.png --info ${GUI_OUT}/whole_e.json && ${CHECK} info ${GUI_OUT}/whole_e.json /edit_mode=true /editor_scenario~indoor")

# The inspector's reward on the watched live head: the step into it, not zeros.
sfgm_gui_test(gui_reward_on_head
  "${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${ED}/reward_head.script --frames 90 --screenshot ${GUI_OUT}/reward_head.png --info ${GUI_OUT}/reward_head.json && ${CHECK} info ${GUI_OUT}/reward_head.json /inspector/preview=true '/inspector/reward_into_total<-0.001' /paused=true")

# Forces you can read: F_g as the velocity it asks for (1 m/s at rest, not a 1333 N spike cut
# at 2.5 m), the social terms at log length; a person hovered is named; a finished episode
# shows its outcome.
sfgm_gui_test(gui_labels_and_forces
  "${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${ED}/hover_person.script --frames 10 --screenshot ${GUI_OUT}/labels.png --info ${GUI_OUT}/labels.json && ${CHECK} info ${GUI_OUT}/labels.json /hovered=\\\"P1\\\" /arrows/F_g/cut=false '/arrows/F_g/velocity_mps>0.9' '/arrows/F_g/length_m<1.2' && ${CHECK} record ${SCENARIOS}/test_indoor.json ${GUI_OUT}/outcome.jsonl 5 && ${X} ${STUDIO} --no-settings --replay ${GUI_OUT}/outcome.jsonl --frame 100000 --frames 3 --screenshot ${GUI_OUT}/outcome.png --info ${GUI_OUT}/outcome.json && ${CHECK} info ${GUI_OUT}/outcome.json '/outcome~ at '")

# What explains the robot's direction: the global path (dashed) and e0's aim point are drawn
# while simulating (and gone with the path layer off); with the state zones on, the mouse over
# the band right of the robot names it d3 (as the inspector writes "d1+d4").
sfgm_gui_test(gui_path_and_zone_labels
  "${X} ${STUDIO} ${SCENARIOS}/test_indoor.json --no-settings --layers -lrf --frames 3 --screenshot ${GUI_OUT}/path_on.png --info ${GUI_OUT}/path_on.json && ${CHECK} probe ${GUI_OUT}/path_on.png ${GUI_OUT}/path_on.json global_path 8 6 && ${CHECK} probe ${GUI_OUT}/path_on.png ${GUI_OUT}/path_on.json local_goal 4 6 && ${X} ${STUDIO} ${SCENARIOS}/test_indoor.json --no-settings --layers -lrf,-path --frames 3 --screenshot ${GUI_OUT}/path_off.png --info ${GUI_OUT}/path_off.json && ${CHECK} probe ${GUI_OUT}/path_off.png ${GUI_OUT}/path_off.json global_path 8 6 absent && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --layers +zones --input-script ${ED}/hover_zone.script --frames 10 --screenshot ${GUI_OUT}/zones.png --info ${GUI_OUT}/zones.json && ${CHECK} info ${GUI_OUT}/zones.json /hovered=\\\"d3\\\" /zone_labels/0~d")

# A small window stays usable: at 800x600 the viewport keeps over half the width, the legend
# strip does not cover the scenario, walls are drawn thicker than the bounds, and the goal's
# ring shows over the robot and the LRF once the robot has arrived.
sfgm_gui_test(gui_small_window
  "${X} ${STUDIO} ${SCENARIOS}/test_indoor.json --no-settings --width 800 --height 600 --layers -lrf --frames 3 --screenshot ${GUI_OUT}/small.png --info ${GUI_OUT}/small.json && ${CHECK} info ${GUI_OUT}/small.json '/camera/viewport/2>400' && ${CHECK} clear ${GUI_OUT}/small.json && ${CHECK} probe ${GUI_OUT}/small.png ${GUI_OUT}/small.json wall 5 20 && ${CHECK} record ${SCENARIOS}/test_indoor.json ${GUI_OUT}/arrived.jsonl 5 && ${X} ${STUDIO} --no-settings --replay ${GUI_OUT}/arrived.jsonl --frame 100000 --frames 3 --screenshot ${GUI_OUT}/arrived.png --info ${GUI_OUT}/arrived.json && ${CHECK} info ${GUI_OUT}/arrived.json '/outcome~SUCCESS' && ${CHECK} probe ${GUI_OUT}/arrived.png ${GUI_OUT}/arrived.json goal 34 300")

# Esc closes an open menu, and the next click on the menu bar opens one (before, Esc left the
# menu open and the click meant to open it closed it).
sfgm_gui_test(gui_menu_after_escape
  "${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${ED}/menu_escape.script --frames 24 --screenshot ${GUI_OUT}/menu_esc.png --info ${GUI_OUT}/menu_esc.json && ${CHECK} info ${GUI_OUT}/menu_esc.json /menu_open=\\\"\\\" && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${ED}/menu_after_escape.script --frames 30 --screenshot ${GUI_OUT}/menu_again.png --info ${GUI_OUT}/menu_again.json && ${CHECK} info ${GUI_OUT}/menu_again.json /menu_open=\\\"File\\\"")

# A script of tests/gui with its placeholder word replaced (output paths of this build),
# written to `output` for the studio's --input-script.
function(sfgm_gui_script source output placeholder value)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ED}/${source})  # an edit re-writes it
  file(READ ${ED}/${source} text)
  string(REPLACE ${placeholder} ${value} text "${text}")
  file(WRITE ${output} "${text}")
endfunction()

# New offers a blank template whose file has no template text, the shipped LRF noise and the
# partner behind the robot; a robot dragged due east with snap on has heading exactly 0 (no
# "-0" anywhere in the file); the camera refits when the bounds change.
sfgm_gui_script(editor_new_blank.script ${GUI_OUT}/editor_new_blank.script EDITOR_NEW_OUT ${GUI_OUT}/editor_new.json)
sfgm_gui_test(gui_editor_new_and_heading
  "rm -f ${GUI_OUT}/editor_new.json && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --edit --input-script ${GUI_OUT}/editor_new_blank.script --frames 60 --screenshot ${GUI_OUT}/editor_new.png --info ${GUI_OUT}/editor_new_info.json && ${CHECK} info ${GUI_OUT}/editor_new.json /name=\\\"untitled\\\" /description=\\\"\\\" /robot/heading_deg=0 /lrf/noise_stddev_m=0.01 /partner/start/0=1.2 /partner/start/1=4 /robot/start/0=3 && ! grep -Eq -- '-0(\\\\.0*)?[],]' ${GUI_OUT}/editor_new.json && ${CHECK} info ${GUI_OUT}/editor_new_info.json '/camera/center/0>2.9' '/camera/center/0<3.1' '/camera/center/1>2.3' '/camera/center/1<2.7'")

# Watching a training: while it runs the status line says "training" and the timeline reads
# frame k of k + 1 (before: "paused" and "frame 108 / 0"); once it ends, the trainer's ring of
# recorded episodes is in the episode list, and one of them replays at a chosen frame.
sfgm_gui_script(training_watch.script ${GUI_OUT}/training_watch.script TRAINING_INFO ${GUI_OUT}/training_mid.json)
sfgm_gui_script(training_replay.script ${GUI_OUT}/training_replay.script TRAINING_REPLAY_INFO ${GUI_OUT}/training_replay.json)
sfgm_gui_test(gui_training_watch_and_replay
  "rm -f ${GUI_OUT}/training_mid.json && ${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --train-episodes 200 --input-script ${GUI_OUT}/training_watch.script --frames 30 --screenshot ${GUI_OUT}/training_end.png --info ${GUI_OUT}/training_end.json && ${CHECK} info ${GUI_OUT}/training_mid.json '/status_line~  training ' /source=\\\"training\\\" && ${CHECK} timeline ${GUI_OUT}/training_mid.json && ${CHECK} timeline ${GUI_OUT}/training_end.json && ${CHECK} info ${GUI_OUT}/training_end.json '/episodes>9' '/episode_labels/0~training ep 1 ' && rm -f ${GUI_OUT}/training_replay.json && { ${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --train-episodes 5 --input-script ${GUI_OUT}/training_replay.script || test $? -eq 70; } && ${CHECK} info ${GUI_OUT}/training_replay.json /source=\\\"episode\\\" /episode=0 '/cursor>10' /scenario~narrow")

# Export a replay as GIF (each frame with its own palette: the background keeps its colour,
# before it turned purple) and as MP4 through ffmpeg (every recorded frame in the file).
sfgm_gui_script(export_video.script ${GUI_OUT}/export_video.script EXPORT_DIR ${GUI_OUT})
sfgm_gui_test(gui_export_gif_mp4
  "rm -f ${GUI_OUT}/export.gif ${GUI_OUT}/export.mp4 && ${CHECK} record ${SCENARIOS}/test_outdoor.json ${GUI_OUT}/export.jsonl 3 && ${X} ${STUDIO} --no-settings --replay ${GUI_OUT}/export.jsonl --input-script ${GUI_OUT}/export_video.script && ${CHECK} gif ${GUI_OUT}/export.gif ${GUI_OUT}/export.json && if command -v ffprobe >/dev/null; then test \"$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 ${GUI_OUT}/export.mp4)\" = \"$(($(wc -l < ${GUI_OUT}/export.jsonl) - 2))\"; else test -s ${GUI_OUT}/export.mp4; fi")

# The force panel plots every term over the whole recorded episode (75 frames of this one),
# the frame shown marked.
sfgm_gui_test(gui_force_panel
  "${CHECK} record ${SCENARIOS}/test_outdoor.json ${GUI_OUT}/forces.jsonl 7 && ${X} ${STUDIO} --no-settings --replay ${GUI_OUT}/forces.jsonl --frame 30 --tab forces --frames 3 --screenshot ${GUI_OUT}/forces.png --info ${GUI_OUT}/forces.json && ${CHECK} info ${GUI_OUT}/forces.json /force_plot_frames=@/frame_count /cursor=30 /plots/F_g/points=@/frame_count /plots/F_kappa/y_labels/0=\\\"0\\\" '/plots/F_kappa/y_labels/1~' '/plots/F_rho/y_labels/1~' '/plots/F_g/y_labels/1~'")

# Out-of-range numbers on the studio's command line are refused before any window opens.
add_test(NAME studio_option_ranges COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/studio_option_ranges.sh ${STUDIO})

# The file browser of Open and Save as: it lists the working directory through the filter,
# a click enters a directory, a double-click opens a file, Save as reopens where the last
# dialog ended, a typed directory is entered with Enter and a typed name is saved there.
add_test(NAME gui_file_browser COMMAND ${ED}/file_browser.sh ${X} ${STUDIO} ${CHECK} ${SCENARIOS} ${GUI_OUT} ${ED})
set_tests_properties(gui_file_browser PROPERTIES TIMEOUT 240 LABELS gui
                     ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/config")

# An export in progress: the UI keeps drawing frames (the frame counter moves on), the
# progress is shown, the Cancel button stops it and leaves no partial file behind.
sfgm_gui_script(export_cancel.script ${GUI_OUT}/export_cancel.script EXPORT_DIR ${GUI_OUT})
sfgm_gui_test(gui_export_cancel
  "rm -f ${GUI_OUT}/cancel.mp4 ${GUI_OUT}/cancel.mp4.partial ${GUI_OUT}/cancel_mid.json ${GUI_OUT}/cancel_end.json && ${CHECK} record ${SCENARIOS}/test_outdoor.json ${GUI_OUT}/cancel.jsonl 3 && ${X} ${STUDIO} --no-settings --replay ${GUI_OUT}/cancel.jsonl --input-script ${GUI_OUT}/export_cancel.script && ${CHECK} info ${GUI_OUT}/cancel_mid.json /export/total=@/frame_count '/export/submitted>0' '/export/cancel_px/0<860' '/export/cancel_px/2>860' '/export/cancel_px/1<96' '/export/cancel_px/3>96' && ${CHECK} info ${GUI_OUT}/cancel_end.json /export=null '/notice~export cancelled' && test ! -e ${GUI_OUT}/cancel.mp4 && test ! -e ${GUI_OUT}/cancel.mp4.partial")

# Drag to perturb through synthetic mouse input: a person held follows the mouse while the
# episode plays, the steps taken meanwhile are recorded with it, and release pauses again.
# While held, the drag label ("dragging P1") and the hover label of P1 under the mouse are two
# agent labels apart from each other and off every agent's disc (before, the drag label was
# drawn over the hover label and over the person); a drag pins nothing.
sfgm_gui_script(drag_person.script ${GUI_OUT}/drag_person.script DRAG_OUT ${GUI_OUT})
sfgm_gui_test(gui_drag_person
  "rm -f ${GUI_OUT}/drag_held.json ${GUI_OUT}/drag_released.json ${GUI_OUT}/drag_back.json && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${GUI_OUT}/drag_person.script && ${CHECK} info ${GUI_OUT}/drag_held.json /drag=\\\"P1\\\" /paused=false '/perturbed_steps>3' '/people_m/0/0>5.2' '/people_m/0/0<5.8' '/people_m/0/1>5.1' '/people_m/0/1<5.7' && ${CHECK} labels_clear ${GUI_OUT}/drag_held.json && ${CHECK} labels_apart ${GUI_OUT}/drag_held.json 2 agent && ${CHECK} info ${GUI_OUT}/drag_released.json /drag=\\\"\\\" /paused=true /pinned=null && ${CHECK} info ${GUI_OUT}/drag_back.json /source=\\\"live\\\" '/people_m/0/0>5.1' '/people_m/0/1>5.0'")

# Side by side: with the policy driving, G adds the fixed mid levels and the tuned levels as
# ghosts, stepped with the live episode; the mid-level ghost is exactly the live episode of a
# run driven by the mid levels (same trial), which in turn shows the policy and tuned ghosts.
set(POLICY ${PROJECT_SOURCE_DIR}/assets/ql-sfgm.policy)
foreach(run policy mid)
  sfgm_gui_script(ghosts.script ${GUI_OUT}/ghosts_${run}.script GHOSTS_INFO ${GUI_OUT}/ghosts_${run}.json)
endforeach()
sfgm_gui_test(gui_ghosts
  "rm -f ${GUI_OUT}/ghosts_policy.json ${GUI_OUT}/ghosts_mid.json && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --policy ${POLICY} --input-script ${GUI_OUT}/ghosts_policy.script && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${GUI_OUT}/ghosts_mid.script && ${CHECK} info ${GUI_OUT}/ghosts_policy.json /frame_index=30 /ghosts/0/source=\\\"fixed\\ \\(mid\\ levels\\)\\\" /ghosts/0/frame_index=30 /ghosts/1/source=\\\"tuned\\ fixed\\\" && ${CHECK} info ${GUI_OUT}/ghosts_mid.json /frame_index=30 /ghosts/0/source=\\\"policy\\\" /ghosts/0/frame_index=30 && ${CHECK} ghost_is_live ${GUI_OUT}/ghosts_policy.json 0 ${GUI_OUT}/ghosts_mid.json")

# Ghosts follow who drives and are told apart: after Training > Drive with the fixed parameters
# the ghosts are the policy and the tuned levels (not a mid-level copy of the live run); each is
# named in the legend by its source, and its colour is its source's in both runs (before, the
# colour followed the slot: blue was the mid levels in one run and the policy in the other).
# The Compare header names each source whole: "fixed (mid levels)", wider than its column,
# is wrapped over its lines (before, cut to "fixed (mid lev").
sfgm_gui_script(ghosts_drive.script ${GUI_OUT}/ghosts_drive.script GHOSTS_DRIVE ${GUI_OUT}/ghosts_drive)
sfgm_gui_test(gui_ghosts_follow_driver
  "rm -f ${GUI_OUT}/ghosts_drive_before.json ${GUI_OUT}/ghosts_drive_after.json && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --policy ${POLICY} --tab compare --input-script ${GUI_OUT}/ghosts_drive.script && ${CHECK} info ${GUI_OUT}/ghosts_drive_before.json /ghosts/0/source=\\\"fixed\\ \\(mid\\ levels\\)\\\" '/legend~ghost: fixed (mid levels)' '/legend~ghost: tuned fixed' /ghosts/0/colour/0=1 '/compare_headers/1/name=\"fixed (mid levels)\"' '/compare_headers/1/text_w>@/compare_headers/1/cell_w' && ${CHECK} headers_whole ${GUI_OUT}/ghosts_drive_before.json 3 && ${CHECK} info ${GUI_OUT}/ghosts_drive_after.json /ghosts/0/source=\\\"policy\\\" /ghosts/1/source=\\\"tuned\\ fixed\\\" '/legend~ghost: policy' '/legend!~ghost: fixed' /ghosts/0/colour/1=0.75 /ghosts/1/colour/0=0.75 '/compare_best/reward sum~'")

# Plots with axes: a 60-episode training draws the return (with its moving average), the
# success rate and the greedy policy's validation success (after episodes 25 and 50), with
# tick values on both axes.
sfgm_gui_test(gui_plots
  "${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --train-episodes 60 --tab training --frames 2 --screenshot ${GUI_OUT}/plots.png --info ${GUI_OUT}/plots.json && ${CHECK} info ${GUI_OUT}/plots.json /plots/return/points=60 '/plots/return/x_labels/2=\"60\"' '/plots/return/y_labels/0!=\"\"' '/plots/success (last 50)/y_labels=[\"0.0\",\"0.5\",\"1.0\"]' '/plots/validation success/points=2' '/plots/validation success/x_labels=[\"25\",\"50\"]' '/plots/validation success/y_range/1>1.01' '/plots/return/title_px/3<@/plots/return/area_px/1'")

# Under 1000 px wide the side panels fold into icon strips: the viewport keeps nearly the
# whole width, and each icon opens its section over it.
sfgm_gui_script(compact_panels.script ${GUI_OUT}/compact_panels.script COMPACT_OUT ${GUI_OUT})
sfgm_gui_test(gui_compact_panels
  "rm -f ${GUI_OUT}/compact_layers.json ${GUI_OUT}/compact_compare.json && ${X} ${STUDIO} ${SCENARIOS}/test_indoor.json --no-settings --width 800 --height 600 --input-script ${GUI_OUT}/compact_panels.script && ${CHECK} info ${GUI_OUT}/compact_layers.json /compact_panels=true '/camera/viewport/2>700' /compact_open=\\\"left:Layers\\\" && ${CHECK} info ${GUI_OUT}/compact_compare.json /compact_open=\\\"right:compare\\\" && ${X} ${STUDIO} ${SCENARIOS}/test_indoor.json --no-settings --width 1280 --height 720 --frames 2 --screenshot ${GUI_OUT}/wide.png --info ${GUI_OUT}/wide.json && ${CHECK} info ${GUI_OUT}/wide.json /compact_panels=false")

# The people's own social forces on request: key 9 turns the people-forces layer on; each
# person's terms (from the pedestrian model, carried by the frame) are arrows from the person
# in the screenshot, and without the key (the layer off by default) they are not drawn.
sfgm_gui_test(gui_people_forces
  "${X} ${STUDIO} ${SCENARIOS}/test_indoor.json --no-settings --layers -lrf --input-script ${ED}/people_forces.script --frames 10 --screenshot ${GUI_OUT}/people_forces_on.png --info ${GUI_OUT}/people_forces_on.json && ${CHECK} info ${GUI_OUT}/people_forces_on.json /layers/people_forces=true /people_forces_frames=2 /people_arrows/0/term=\\\"goal\\\" '/people_arrows/0/mps2>1.5' && ${CHECK} probe ${GUI_OUT}/people_forces_on.png ${GUI_OUT}/people_forces_on.json person_force 3 4 && ${X} ${STUDIO} ${SCENARIOS}/test_indoor.json --no-settings --layers -lrf --input-script ${ED}/people_forces_off.script --frames 10 --screenshot ${GUI_OUT}/people_forces_off.png --info ${GUI_OUT}/people_forces_off.json && ${CHECK} info ${GUI_OUT}/people_forces_off.json /layers/people_forces=false && ${CHECK} probe ${GUI_OUT}/people_forces_off.png ${GUI_OUT}/people_forces_off.json person_force 3 4 absent")

# What the viewport shows goes into a video: the side-by-side ghosts (their blue trail and robot
# outline) and the overlays (the legend's text) are in the exported GIF's last frame. The
# policy ghost's trail: 200 pixels or more near its blue, more than its legend swatch could give
# (the GIF's palette, of the frame's most frequent colours, shares one entry for both blues).
sfgm_gui_script(export_ghosts.script ${GUI_OUT}/export_ghosts.script EXPORT_DIR ${GUI_OUT})
sfgm_gui_test(gui_export_ghosts_and_labels
  "rm -f ${GUI_OUT}/ghosts.gif && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${GUI_OUT}/export_ghosts.script && ${CHECK} info ${GUI_OUT}/ghosts_export.json /ghosts/0/source=\\\"policy\\\" && ${CHECK} gif_colour ${GUI_OUT}/ghosts.gif 91 167 222 30 200 && ${CHECK} gif_colour ${GUI_OUT}/ghosts.gif 225 228 235 8 30")

# A recording keeps the hand of drag to perturb: a drag, exported through File > Export
# trajectory as .jsonl, replays with the hand in its frames and the yellow hand line drawn.
sfgm_gui_script(drag_record.script ${GUI_OUT}/drag_record.script DRAG_OUT ${GUI_OUT})
sfgm_gui_test(gui_drag_recorded
  "rm -f ${GUI_OUT}/drag.jsonl && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${GUI_OUT}/drag_record.script && test -s ${GUI_OUT}/drag.jsonl && ${X} ${STUDIO} --no-settings --replay ${GUI_OUT}/drag.jsonl --frame 2 --layers -lrf --frames 3 --screenshot ${GUI_OUT}/drag_replay.png --info ${GUI_OUT}/drag_replay.json && ${CHECK} info ${GUI_OUT}/drag_replay.json /source=\\\"episode\\\" /hand/agent=\\\"person\\\" /hand/person=0 && ${CHECK} probe ${GUI_OUT}/drag_replay.png ${GUI_OUT}/drag_replay.json hand 3 4")

# Edit mode folds its panels under 1000 px like simulate mode: at 800x600 the scene keeps the
# width, T opens the tools and P the properties over it, and the goal is drawn in the viewport.
sfgm_gui_script(edit_compact.script ${GUI_OUT}/edit_compact.script COMPACT_OUT ${GUI_OUT})
sfgm_gui_test(gui_edit_compact_panels
  "rm -f ${GUI_OUT}/edit_tools.json ${GUI_OUT}/edit_props.json && ${X} ${STUDIO} ${SCENARIOS}/test_indoor.json --no-settings --edit --width 800 --height 600 --input-script ${GUI_OUT}/edit_compact.script --frames 30 --screenshot ${GUI_OUT}/edit_compact.png --info ${GUI_OUT}/edit_compact.json && ${CHECK} info ${GUI_OUT}/edit_tools.json /edit_mode=true /compact_panels=true '/camera/viewport/2>700' /compact_open=\\\"left:Tools\\\" && ${CHECK} info ${GUI_OUT}/edit_props.json /compact_open=\\\"right:Properties\\\" && ${CHECK} info ${GUI_OUT}/edit_compact.json /compact_open=\\\"\\\" && ${CHECK} probe ${GUI_OUT}/edit_compact.png ${GUI_OUT}/edit_compact.json goal 34 100")

# Watching a training whole: each shown episode plays once trained while the training waits,
# and a kept episode clicked during the training pauses it and plays at 1x.
sfgm_gui_script(training_play_whole.script ${GUI_OUT}/training_play_whole.script TRAIN_OUT ${GUI_OUT})
sfgm_gui_test(gui_training_play_whole
  "rm -f ${GUI_OUT}/play_a.json ${GUI_OUT}/play_b.json ${GUI_OUT}/play_picked.json && { ${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --tab training --input-script ${GUI_OUT}/training_play_whole.script || test $? -eq 70; } && ${CHECK} info ${GUI_OUT}/play_a.json /training_phase=\\\"running\\\" /training_done=1 '/training_playing~training ep 1 ' /source=\\\"episode\\\" && ${CHECK} info ${GUI_OUT}/play_b.json /training_done=1 '/cursor>20' && ${CHECK} info ${GUI_OUT}/play_picked.json /training_phase=\\\"paused\\\" /source=\\\"episode\\\" /speed=1 '/training_kept>0'")

# Every label of a frame goes through one placer: with every layer on in the crowded outdoor
# test (the robot's force terms, the people's own forces and the state zones' names around the
# robot), no label covers another, zone names included (issue #13: robot and people force
# labels overlapped near the robot; the zone names, drawn apart from the placer, were covered
# by force labels: 3 overlapping pairs in this frame). --frame-dt 0.05: the 150 frames play 7.5 s
# (frame 75, where the people crowd the robot) by the studio's clock, on any machine; at the
# default 1/60 s that would take 450 frames.
sfgm_gui_test(gui_labels_apart
  "${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --play --frame-dt 0.05 --frames 150 --layers all --screenshot ${GUI_OUT}/labels_apart.png --info ${GUI_OUT}/labels_apart.json && ${CHECK} labels_apart ${GUI_OUT}/labels_apart.json 12 zone force people_force")

# Labels make way for what they name: no label box covers the robot's, the partner's or a
# person's disc, or crosses a force arrow of the robot (before, the F_kappa label hid the robot
# and its F_g and F_guide arrows, and a person's force label sat on the robot), in the crowded
# outdoor frame with every layer on and in the indoor start; none is under the outcome banner
# or cut at the viewport's edge (a 900 px window at the end of an indoor replay).
sfgm_gui_test(gui_labels_clear_of_agents
  "${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --play --frame-dt 0.05 --frames 150 --layers all --screenshot ${GUI_OUT}/labels_clear_a.png --info ${GUI_OUT}/labels_clear_a.json && ${CHECK} labels_clear ${GUI_OUT}/labels_clear_a.json && ${X} ${STUDIO} ${SCENARIOS}/test_indoor.json --no-settings --play --frame-dt 0.05 --frames 60 --layers all --screenshot ${GUI_OUT}/labels_clear_b.png --info ${GUI_OUT}/labels_clear_b.json && ${CHECK} labels_clear ${GUI_OUT}/labels_clear_b.json && ${CHECK} record ${SCENARIOS}/test_indoor.json ${GUI_OUT}/labels_clear.jsonl 5 && ${X} ${STUDIO} --no-settings --replay ${GUI_OUT}/labels_clear.jsonl --frame 100000 --width 900 --height 600 --layers all --frames 3 --screenshot ${GUI_OUT}/labels_clear_c.png --info ${GUI_OUT}/labels_clear_c.json && ${CHECK} info ${GUI_OUT}/labels_clear_c.json '/outcome~SUCCESS' && ${CHECK} labels_clear ${GUI_OUT}/labels_clear_c.json")

# The Routes layer closes a looping route to its first waypoint, as the simulation walks it (before,
# to the start: a diagonal from (8, 4) to (2, 8) through whatever stands there). A point on that
# diagonal is background; one on the route's first leg is drawn.
sfgm_gui_test(gui_route_loop
  "${X} ${STUDIO} ${ED}/route_loop.json --no-settings --layers -lrf,-path,+routes --frames 3 --screenshot ${GUI_OUT}/route_loop.png --info ${GUI_OUT}/route_loop.json && ${CHECK} world_pixel ${GUI_OUT}/route_loop.png ${GUI_OUT}/route_loop.json 5.6 5.6 background && ${CHECK} world_pixel ${GUI_OUT}/route_loop.png ${GUI_OUT}/route_loop.json 5.3 8.0 drawn && ${CHECK} world_pixel ${GUI_OUT}/route_loop.png ${GUI_OUT}/route_loop.json 8.0 6.3 drawn")

# Esc closes the F1 help and the file browser; the browser opened a second time has its proposed
# name selected, so what is typed replaces it.
sfgm_gui_script(escape_closes.script ${GUI_OUT}/escape_closes.script ESC_OUT ${GUI_OUT})
sfgm_gui_test(gui_escape_closes
  "rm -f ${GUI_OUT}/esc_*.json && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${GUI_OUT}/escape_closes.script && ${CHECK} info ${GUI_OUT}/esc_help_open.json help:F1=Keyboard 'help:Left drag on a person or the partner=drag to perturb' && ${CHECK} info ${GUI_OUT}/esc_help_closed.json /help_rows=[] && ${CHECK} info ${GUI_OUT}/esc_dialog_open.json /file_dialog/typed=\\\"trajectory.csv\\\" && ${CHECK} info ${GUI_OUT}/esc_dialog_closed.json /file_dialog=null && ${CHECK} info ${GUI_OUT}/esc_dialog_typed.json /file_dialog/typed=\\\"t2.csv\\\"")

# The CSV trajectory export holds the people's positions (docs/STUDIO.md says it shows dragged
# positions; before, it had no people columns): P1 of test_outdoor starts at (4, 2.6).
sfgm_gui_script(export_csv.script ${GUI_OUT}/export_csv.script CSV_OUT ${GUI_OUT})
sfgm_gui_test(gui_export_csv_people
  "rm -f ${GUI_OUT}/people.csv && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${GUI_OUT}/export_csv.script && head -n 1 ${GUI_OUT}/people.csv | grep -q ',person_0_x_m,person_0_y_m' && awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == \"person_0_x_m\") c = i } NR == 2 { exit !(($c - 4) ^ 2 < 1e-9 && ($(c + 1) - 2.6) ^ 2 < 1e-9) }' ${GUI_OUT}/people.csv")

# Starting a training over a finished one whose policy is not saved asks first (before, the
# first was silently dropped and the episode list mixed both under the same names).
sfgm_gui_script(training_again.script ${GUI_OUT}/training_again.script AGAIN_OUT ${GUI_OUT})
sfgm_gui_test(gui_training_again_asks
  "rm -f ${GUI_OUT}/again_*.json && { ${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --train-episodes 3 --input-script ${GUI_OUT}/training_again.script || test $? -eq 70; } && ${CHECK} info ${GUI_OUT}/again_asked.json /unsaved_prompt=\\\"new_training\\\" /training_run=1 /training_done=3 && ${CHECK} info ${GUI_OUT}/again_cancelled.json /unsaved_prompt=\\\"\\\" /training_run=1 /training_done=3 /training_phase=\\\"finished\\\"")

# What the status says of a training is how it stands: a kept episode played after the training's
# end is not "training paused: ..."; pausing a training also pauses the episode it waits for.
sfgm_gui_script(training_status.script ${GUI_OUT}/training_status.script STATUS_OUT ${GUI_OUT})
sfgm_gui_script(training_pause_playing.script ${GUI_OUT}/training_pause_playing.script STATUS_OUT ${GUI_OUT})
sfgm_gui_test(gui_training_status
  "rm -f ${GUI_OUT}/status_*.json && { ${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --train-episodes 3 --tab training --input-script ${GUI_OUT}/training_status.script || test $? -eq 70; } && ${CHECK} info ${GUI_OUT}/status_kept.json /source=\\\"episode\\\" '/notice~playing training episode' '/notice!~training paused' /training_phase=\\\"finished\\\" && { ${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --tab training --input-script ${GUI_OUT}/training_pause_playing.script || test $? -eq 70; } && ${CHECK} info ${GUI_OUT}/status_paused.json /training_phase=\\\"paused\\\" /source=\\\"episode\\\" /paused=true")

# A kept training episode replayed shows the Q-tables of the training that ran it (before, the
# loaded policy's).
sfgm_gui_script(training_q_source.script ${GUI_OUT}/training_q_source.script QSRC_OUT ${GUI_OUT})
sfgm_gui_test(gui_training_q_source
  "rm -f ${GUI_OUT}/qsrc_*.json && { ${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --policy ${POLICY} --train-episodes 3 --tab q-values --input-script ${GUI_OUT}/training_q_source.script || test $? -eq 70; } && ${CHECK} info ${GUI_OUT}/qsrc_kept.json /source=\\\"episode\\\" '/episode_labels/0~training ep 1 ' '/q_source~training that ran' && ${CHECK} info ${GUI_OUT}/qsrc_live.json '/q_source~ql-sfgm'")

# What a simulator viewer has: the camera follows the robot (V), one key switches between the
# policy and the fixed parameters (P), and View > Reset layers to their defaults.
sfgm_gui_script(viewer_keys.script ${GUI_OUT}/viewer_keys.script VIEW_OUT ${GUI_OUT})
sfgm_gui_test(gui_viewer_keys
  "rm -f ${GUI_OUT}/view_*.json && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --layers all --input-script ${GUI_OUT}/viewer_keys.script && ${CHECK} info ${GUI_OUT}/view_follow.json /follow_robot=true /frame_index=20 /camera/center/0=@/robot/x /camera/center/1=@/robot/y && ${CHECK} info ${GUI_OUT}/view_policy.json '/driving~policy' && ${CHECK} info ${GUI_OUT}/view_fixed.json '/driving~mid levels' && ${CHECK} info ${GUI_OUT}/view_reset.json /layers/zones=false /layers/lrf=true /layers/people_forces=false && ${CHECK} info ${GUI_OUT}/view_follow.json /layers/zones=true")

# A wait_* step whose condition never comes stops the studio with an error naming the script's
# line once its wall-time limit is spent, instead of running into the test's timeout.
sfgm_gui_test(gui_script_wait_limit
  "if ${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --script-wait-limit 1 --input-script ${CMAKE_CURRENT_SOURCE_DIR}/wait_limit.script >${GUI_OUT}/wait_limit.log 2>&1; then echo 'the studio ended its script normally'; exit 1; fi && grep 'wait_limit.script:2: wait_training_end still waiting after 1 s' ${GUI_OUT}/wait_limit.log")

# A route of one waypoint drawn with "loop" ticked keeps its loop, as a walk back and forth: the
# start is written as the way back (before, the loop was silently dropped from the file).
sfgm_gui_script(route_one_waypoint.script ${GUI_OUT}/route_one_waypoint.script ROUTE_OUT ${GUI_OUT}/route_one.json)
sfgm_gui_test(gui_route_one_waypoint_loop
  "rm -f ${GUI_OUT}/route_one.json && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --edit --input-script ${GUI_OUT}/route_one_waypoint.script && ${CHECK} info ${GUI_OUT}/route_one.json /people/0/loop=true /people/0/waypoints/0/0=6 /people/0/waypoints/1/0=3 /people/0/waypoints/1/1=6 && ${SFGM_CLI} validate ${GUI_OUT}/route_one.json")

# A click in the viewport that leaves a text field only leaves it (before, it also placed a person,
# outside the bounds, and one undo took the description typed before with it); the person tool
# places nobody outside the bounds.
sfgm_gui_script(edit_leave_field.script ${GUI_OUT}/edit_leave_field.script LEAVE_OUT ${GUI_OUT})
sfgm_gui_test(gui_edit_leave_text_field
  "rm -f ${GUI_OUT}/leave_*.json && { ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --edit --input-script ${GUI_OUT}/edit_leave_field.script || test $? -eq 70; } && ${CHECK} info ${GUI_OUT}/leave_left.json /editor/people=[] '/editor/description=\"A T-junction office\"' && ${CHECK} info ${GUI_OUT}/leave_outside.json /editor/people=[] '/notice~outside the bounds' && ${CHECK} info ${GUI_OUT}/leave_undone.json /editor/people=[] '/editor/description=\"A T-junction office\"'")

# A standing person on the straight way to the goal: the editor's path goes round him, as the
# episode plans it (before, it ran through him with "No problems").
sfgm_gui_script(edit_standing_person.script ${GUI_OUT}/edit_standing_person.script STANDING_OUT ${GUI_OUT})
sfgm_gui_test(gui_edit_standing_person
  "rm -f ${GUI_OUT}/standing_*.json && { ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --edit --input-script ${GUI_OUT}/edit_standing_person.script || test $? -eq 70; } && ${CHECK} info ${GUI_OUT}/standing_round.json '/editor/people/0/waypoints=0' '/editor/path_length_m>6.05' /editor/people_on_path=[] /editor/issues=[]")

# Stepping back after a drag: Compare counts every source up to the frame shown, and the
# Simulation panel gives that frame's time and status beside the head's time (before, both
# described the live head).
sfgm_gui_script(back_after_drag.script ${GUI_OUT}/back_after_drag.script BACK_OUT ${GUI_OUT})
sfgm_gui_test(gui_back_after_drag
  "rm -f ${GUI_OUT}/back_after_drag.json && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --policy ${POLICY} --tab compare --input-script ${GUI_OUT}/back_after_drag.script && ${CHECK} info ${GUI_OUT}/back_after_drag.json '/perturbed_steps>3' /source=\\\"live\\\" '/cursor>4' '/compare_frames>@/cursor' '/compare_frames<@/frame_count' '/simulation_panel/time~(head ' '/simulation_panel/status~running'")

# The state codes (p0..p3, b0.., f0.., h0.., s0..s4, d0..d4) have a key: the F1 help lists what
# each means (the Inspector's state rows show the same key on hover); before, nothing said it.
sfgm_gui_test(gui_state_code_key
  "${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${ED}/help_keys.script --frames 12 --screenshot ${GUI_OUT}/state_key.png --info ${GUI_OUT}/state_key.json && ${CHECK} info ${GUI_OUT}/state_key.json 'help:state b0..b2=b0 towards the robot' 'help:state f0..f3=f0 at the robot' 'help:state h0..h2=h0 within the tolerance' 'help:state s0..s4=s1 front-left' 'help:state d0..d4=d2 front-right' 'help:state p0..p3=p1 in the comfort band'")

# New takes the blank template at the size of the scenario open last (before, always 10 x 8 m);
# Save as proposes the scenario's name as its file name (before, "scenario.json" for any new one).
sfgm_gui_script(editor_new_named.script ${GUI_OUT}/editor_new_named.script NAMED_OUT ${GUI_OUT})
sfgm_gui_test(gui_editor_new_sized_and_named
  "rm -f ${GUI_OUT}/new_named.json T_junction_office.json && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --edit --input-script ${GUI_OUT}/editor_new_named.script && ${CHECK} info ${GUI_OUT}/new_named.json '/editor/save_as/typed=\"T_junction_office.json\"' '/editor/name=\"T junction (office)\"' && ${CHECK} info T_junction_office.json /bounds/max/0=10.7 /bounds/max/1=9.6 '/name=\"T junction (office)\"' && ${SFGM_CLI} validate T_junction_office.json")

# Loop playback (O) plays an episode again from its first frame at its end (before, it paused
# there); pause on collision (Shift+C) stops playing at a frame with a collision, looping or not.
foreach(run loop_collision loop_only)
  sfgm_gui_script(${run}.script ${GUI_OUT}/${run}.script LOOP_OUT ${GUI_OUT})
endforeach()
sfgm_gui_test(gui_loop_and_pause_on_collision
  "rm -f ${GUI_OUT}/loop_*.json && ${SFGM_CLI} run ${SCENARIOS}/behaviour/t_junction_office.json --seed 9 --record ${GUI_OUT}/collision.jsonl >/dev/null && ${X} ${STUDIO} --no-settings --replay ${GUI_OUT}/collision.jsonl --frame-dt 0.1 --input-script ${GUI_OUT}/loop_only.script && ${CHECK} info ${GUI_OUT}/loop_only.json /loop_playback=true /paused=false '/cursor<100' && ${X} ${STUDIO} --no-settings --replay ${GUI_OUT}/collision.jsonl --frame-dt 0.1 --input-script ${GUI_OUT}/loop_collision.script && ${CHECK} info ${GUI_OUT}/loop_collision.json /pause_on_collision=true /paused=true '/cursor>100' '/cursor<142'")

# Edit mode draws the metric grid of simulate mode under the drawing (before, none): on the blank
# template the 1 m line x = 2 m is drawn at (2, 7.5), and the point (2.5, 7.5) between lines is not.
sfgm_gui_script(edit_grid.script ${GUI_OUT}/edit_grid.script GRID_OUT ${GUI_OUT})
sfgm_gui_test(gui_edit_grid
  "rm -f ${GUI_OUT}/edit_grid.json && { ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --edit --input-script ${GUI_OUT}/edit_grid.script || test $? -eq 70; } && ${CHECK} world_pixel ${GUI_OUT}/edit_grid.png ${GUI_OUT}/edit_grid.json 2.0 7.5 drawn && ${CHECK} world_pixel ${GUI_OUT}/edit_grid.png ${GUI_OUT}/edit_grid.json 2.5 7.5 background")

# Click an agent to pin it in the Inspector: a click in place on P1 pins it without playing the
# paused episode; the pinned values are P1's at the frame shown after five steps; a click on
# empty floor unpins; the robot pinned on the first frame has its forces; Esc unpins (before,
# a click did nothing but start a drag).
sfgm_gui_script(pin_agent.script ${GUI_OUT}/pin_agent.script PIN_OUT ${GUI_OUT})
sfgm_gui_test(gui_pin_agent
  "rm -f ${GUI_OUT}/pin_*.json && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${GUI_OUT}/pin_agent.script && ${CHECK} info ${GUI_OUT}/pin_person.json /pinned/name=\\\"P1\\\" /pinned/kind=\\\"person\\\" /pinned/position_m=@/people_m/0 /paused=true /cursor=0 /perturbed_steps=0 /drag=\\\"\\\" && ${CHECK} info ${GUI_OUT}/pin_stepped.json /pinned/name=\\\"P1\\\" /pinned/frame_index=5 /frame_index=5 /pinned/position_m=@/people_m/0 '/pinned/speed_mps>0' && ${CHECK} info ${GUI_OUT}/pin_floor.json /pinned=null && ${CHECK} info ${GUI_OUT}/pin_robot.json /pinned/kind=\\\"robot\\\" /pinned/frame_index=0 '/pinned/forces/F_guide/0>-1e9' '/notice~pinned robot' && ${CHECK} info ${GUI_OUT}/pin_esc.json /pinned=null 'help:Click on the robot, the partner or a person=pin it in the Inspector'")

# Ghosts shown or hidden one source at a time: Shift+2 hides the policy's ghost (it leaves the
# legend and its robot is no longer drawn), the Simulation menu's entry the tuned one; both keep
# running for Compare (before, every ghost or none).
sfgm_gui_script(ghosts_shown.script ${GUI_OUT}/ghosts_shown.script GSHOWN_OUT ${GUI_OUT})
sfgm_gui_test(gui_ghosts_shown
  "rm -f ${GUI_OUT}/ghosts_all.json ${GUI_OUT}/ghosts_no_policy.json ${GUI_OUT}/ghosts_none.json && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --tab compare --input-script ${GUI_OUT}/ghosts_shown.script && ${CHECK} info ${GUI_OUT}/ghosts_all.json /ghosts/0/source=\\\"policy\\\" /ghosts/0/shown=true '/legend~ghost: policy' '/legend~ghost: tuned fixed' && ${CHECK} info ${GUI_OUT}/ghosts_no_policy.json /ghosts/0/shown=false /ghosts/1/shown=true '/legend!~ghost: policy' '/legend~ghost: tuned fixed' /ghosts/0/frame_index=20 && ${CHECK} ghost_drawn ${GUI_OUT}/ghosts_all.png ${GUI_OUT}/ghosts_all.json 0 drawn && ${CHECK} ghost_drawn ${GUI_OUT}/ghosts_no_policy.png ${GUI_OUT}/ghosts_no_policy.json 0 absent && ${CHECK} ghost_drawn ${GUI_OUT}/ghosts_no_policy.png ${GUI_OUT}/ghosts_no_policy.json 1 drawn && ${CHECK} info ${GUI_OUT}/ghosts_none.json /ghosts/1/shown=false '/legend!~ghost:' 'help:Shift+2=Show the ghost: policy'")

# The ruler (M): a drag from (4, 2.6) to (5, 6) measures 3.54 m at 73.6 deg and neither pins nor
# drags P1, where it starts; in edit mode a drag measures and the editor draws nothing; Esc
# leaves it (before, no measure tool).
sfgm_gui_script(ruler.script ${GUI_OUT}/ruler.script RULER_OUT ${GUI_OUT})
sfgm_gui_test(gui_ruler
  "rm -f ${GUI_OUT}/ruler_*.json && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${GUI_OUT}/ruler.script && ${CHECK} info ${GUI_OUT}/ruler_dragging.json /ruler/dragging=true /drag=\\\"\\\" && ${CHECK} info ${GUI_OUT}/ruler_sim.json /ruler/dragging=false '/ruler/length_m>3.50' '/ruler/length_m<3.58' '/ruler/angle_deg>73.0' '/ruler/angle_deg<74.2' /pinned=null /perturbed_steps=0 /paused=true && ${CHECK} info ${GUI_OUT}/ruler_edit.json /edit_mode=true '/ruler/length_m>2.95' '/ruler/length_m<3.05' '/ruler/angle_deg>89.0' '/ruler/angle_deg<91.0' /editor/dirty=false && ${CHECK} info ${GUI_OUT}/ruler_off.json /ruler=null help:M=Ruler")

# Jump to a typed frame or time (Ctrl+J, the timeline's field): "12" shows frame 12, "1.55s" frame
# 16 (the first at or after 1.55 s); "999" and "abc" are refused with a message naming the
# episode's range and the frame stays (before, only the scrubber).
sfgm_gui_script(jump.script ${GUI_OUT}/jump.script JUMP_OUT ${GUI_OUT})
sfgm_gui_test(gui_jump
  "rm -f ${GUI_OUT}/jump_*.json && ${X} ${STUDIO} ${SCENARIOS}/test_outdoor.json --no-settings --input-script ${GUI_OUT}/jump.script && ${CHECK} info ${GUI_OUT}/jump_frame.json /cursor=12 /frame_index=12 /jump/error=\\\"\\\" && ${CHECK} info ${GUI_OUT}/jump_time.json /cursor=16 /frame_index=16 && ${CHECK} info ${GUI_OUT}/jump_range.json /cursor=16 '/jump/error~frame 999 is outside this episode (frames 0-' '/notice~jump:' && ${CHECK} info ${GUI_OUT}/jump_invalid.json /cursor=16 '/jump/error~neither a frame number (123) nor a time (12.5s)' 'help:Ctrl+J=Jump to a frame or time'")

# The export's progress box does not cover the outcome banner: during an export of a finished
# replay shown at its last frame, the banner sits wholly below the box (before, the box covered
# it; the banner goes under the box while one runs).
sfgm_gui_script(export_banner.script ${GUI_OUT}/export_banner.script BANNER_OUT ${GUI_OUT})
sfgm_gui_test(gui_export_clear_of_banner
  "rm -f ${GUI_OUT}/banner.mp4 ${GUI_OUT}/banner_export.json && ${CHECK} record ${SCENARIOS}/test_indoor.json ${GUI_OUT}/banner.jsonl 5 && ${X} ${STUDIO} --no-settings --width 900 --height 600 --replay ${GUI_OUT}/banner.jsonl --input-script ${GUI_OUT}/export_banner.script && ${CHECK} info ${GUI_OUT}/banner_export.json '/outcome~ at ' '/export/submitted>0' '/outcome_px/1>@/export/box_px/3' '/export/box_px/2>@/outcome_px/0'")

# A ghost is named on hover by its source (before, no legend entry, label or hover text told the
# ghosts apart), and a hidden one is not: a first run finds the policy ghost's robot after 120
# steps of test_indoor (both runs have ended by then, 1.6 m apart), a second (the same trial)
# hovers it, then hides it with Shift+2.
sfgm_gui_script(ghost_hover.script ${GUI_OUT}/ghost_hover.script HOVER_OUT ${GUI_OUT})
sfgm_gui_test(gui_ghost_hover
  "rm -f ${GUI_OUT}/ghost_where.json ${GUI_OUT}/ghost_hovered.json ${GUI_OUT}/ghost_hidden.json && ${X} ${STUDIO} ${SCENARIOS}/test_indoor.json --no-settings --input-script ${GUI_OUT}/ghost_hover.script && P=$(${CHECK} ghost_world ${GUI_OUT}/ghost_where.json 0) && printf 'wait 3\\nkey G\\nwait 3\\ntap RIGHT 60\\nwait 5\\ntap RIGHT 60\\nwait 5\\nmove %s\\nwait 3\\ninfo ${GUI_OUT}/ghost_hovered.json\\nkey 2 shift\\nwait 3\\ninfo ${GUI_OUT}/ghost_hidden.json\\nquit\\n' \"$P\" > ${GUI_OUT}/ghost_hover2.script && ${X} ${STUDIO} ${SCENARIOS}/test_indoor.json --no-settings --input-script ${GUI_OUT}/ghost_hover2.script && ${CHECK} info ${GUI_OUT}/ghost_where.json /ghosts/0/source=\\\"policy\\\" && ${CHECK} info ${GUI_OUT}/ghost_hovered.json '/hovered=\"ghost: policy\"' && ${CHECK} info ${GUI_OUT}/ghost_hidden.json /ghosts/0/shown=false '/hovered!~ghost'")

# Recorded crowds (scenario format 3, bench_recorded_30): the replayed people are drawn in their
# own colour, not the simulated people's; hovered, one is named by his track id; the timeline
# shows the track time inside the window (5.4 s of [5, 65] four steps in) and after 2 s of play.
sfgm_gui_script(recorded_play.script ${GUI_OUT}/recorded_play.script REC_OUT ${GUI_OUT})
sfgm_gui_test(gui_recorded_crowd
  "rm -f ${GUI_OUT}/recorded_play.json && ${X} ${STUDIO} ${SCENARIOS}/bench/bench_recorded_30.json --no-settings --input-script ${ED}/recorded_hover.script --frames 10 --screenshot ${GUI_OUT}/recorded_hover.png --info ${GUI_OUT}/recorded_hover.json && ${CHECK} info ${GUI_OUT}/recorded_hover.json /frame_index=4 '/hovered=\"track 5 (recorded)\"' /track_ids/29=30 '/timeline_label~track time 5.4 s of [5, 65]' && ${X} ${STUDIO} ${SCENARIOS}/bench/bench_recorded_30.json --no-settings --layers -lrf,-forces --input-script ${GUI_OUT}/recorded_play.script && ${CHECK} info ${GUI_OUT}/recorded_play.json '/time_s>1.8' '/time_s<2.3' '/timeline_label~track time 7.' '/timeline_label~ s of [5, 65]' '/legend~recorded people' && ${CHECK} probe ${GUI_OUT}/recorded_play.png ${GUI_OUT}/recorded_play.json replayed 6 8 && ${CHECK} probe ${GUI_OUT}/recorded_play.png ${GUI_OUT}/recorded_play.json replayed_as_person 6 8 absent")

# The editor opens a format 3 scenario with its tracks drawn, moves the robot's start and the
# goal, and saves it as into another folder: the track file is copied beside it, so the saved
# scenario loads (`sfgm validate`) with the start and goal moved.
set(REC_SRC ${GUI_OUT}/recorded_src)
sfgm_gui_script(recorded_edit.script ${GUI_OUT}/recorded_edit.script REC_OUT ${GUI_OUT})
sfgm_gui_test(gui_editor_recorded
  "rm -rf ${REC_SRC} ${GUI_OUT}/recorded_dst ${GUI_OUT}/editor_recorded*.json && mkdir -p ${REC_SRC} ${GUI_OUT}/recorded_dst && cp ${SCENARIOS}/bench/bench_recorded_30.json ${SCENARIOS}/bench/crowd30_trajnet.txt ${REC_SRC}/ && ${X} ${STUDIO} ${REC_SRC}/bench_recorded_30.json --no-settings --edit --input-script ${GUI_OUT}/recorded_edit.script && ${CHECK} info ${GUI_OUT}/editor_recorded.json /edit_mode=true /editor/crowd_tracks/0/replayed=30 '/editor/crowd_tracks/0/file=\"crowd30_trajnet.txt\"' && ${CHECK} probe ${GUI_OUT}/editor_recorded.png ${GUI_OUT}/editor_recorded.json replayed_track 6 8 && ${CHECK} info ${GUI_OUT}/editor_recorded_moved.json /editor/robot_start=[4,7] /editor/goal=[15,5] /editor/dirty=true && ${CHECK} info ${GUI_OUT}/editor_recorded_saved.json /editor/dirty=false '/notice~copied crowd30_trajnet.txt beside it' && cmp ${REC_SRC}/crowd30_trajnet.txt ${GUI_OUT}/recorded_dst/crowd30_trajnet.txt && ${SFGM_CLI} validate ${GUI_OUT}/recorded_dst/moved.json && ${CHECK} info ${GUI_OUT}/recorded_dst/moved.json /robot/start=[4,7] /goal/position=[15,5] /crowd_tracks/0/file=\\\"crowd30_trajnet.txt\\\"")

# Simulate mode's Save as (its own save path) copies the track file beside the new file too.
set(REC_SIM_SRC ${GUI_OUT}/recorded_sim_src)
sfgm_gui_script(recorded_save_as.script ${GUI_OUT}/recorded_save_as.script REC_OUT ${GUI_OUT})
sfgm_gui_test(gui_recorded_save_as
  "rm -rf ${REC_SIM_SRC} ${GUI_OUT}/recorded_sim_dst ${GUI_OUT}/recorded_save_as.json && mkdir -p ${REC_SIM_SRC} ${GUI_OUT}/recorded_sim_dst && cp ${SCENARIOS}/bench/bench_recorded_30.json ${SCENARIOS}/bench/crowd30_trajnet.txt ${REC_SIM_SRC}/ && ${X} ${STUDIO} ${REC_SIM_SRC}/bench_recorded_30.json --no-settings --input-script ${GUI_OUT}/recorded_save_as.script && ${CHECK} info ${GUI_OUT}/recorded_save_as.json '/notice~copied crowd30_trajnet.txt beside it' /edit_mode=false && cmp ${REC_SIM_SRC}/crowd30_trajnet.txt ${GUI_OUT}/recorded_sim_dst/crowd30_trajnet.txt && ${SFGM_CLI} validate ${GUI_OUT}/recorded_sim_dst/copy.json")

# Validation per tier: a 60-episode training validated on the tier folders (7 scenarios of each
# tier, after episodes 25 and 50) draws one curve per tier, each in its colour with its legend
# entry, on the same 0..1 axes; on a folder it draws that folder's tier; "none" draws none.
sfgm_gui_test(gui_training_validation_tiers
  "${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --train-episodes 60 --validate-on tiers --tab training --frames 2 --screenshot ${GUI_OUT}/validation_tiers.png --info ${GUI_OUT}/validation_tiers.json && ${CHECK} info ${GUI_OUT}/validation_tiers.json '/plots/validation success/series/0/label=\"easy\"' '/plots/validation success/series/1/label=\"medium\"' '/plots/validation success/series/2/label=\"hard\"' '/plots/validation success/series/3/label=\"stress\"' '/plots/validation success/series/3/points=2' '/plots/validation success/x_labels=[\"25\",\"50\"]' '/plots/validation success/y_labels=[\"0.0\",\"0.5\",\"1.0\"]' '/training/validation_on~28 held-out scenarios' '/training/validation_tiers/hard/1>-0.01' '/plots/validation success/area_px/3<720' && ${CHECK} plot_series ${GUI_OUT}/validation_tiers.png ${GUI_OUT}/validation_tiers.json 'validation success' 50 && ${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --train-episodes 30 --validate-on ${SCENARIOS}/tiers/hard --validate-per-tier 2 --tab training --frames 2 --screenshot ${GUI_OUT}/validation_folder.png --info ${GUI_OUT}/validation_folder.json && ${CHECK} info ${GUI_OUT}/validation_folder.json '/plots/validation success/series/0/label=\"hard\"' '/plots/validation success/points=1' '/training/validation_on~2 held-out scenarios' && ${CHECK} plot_series ${GUI_OUT}/validation_folder.png ${GUI_OUT}/validation_folder.json 'validation success' 5 && ${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --train-episodes 30 --validate-on none --tab training --frames 2 --screenshot ${GUI_OUT}/validation_none.png --info ${GUI_OUT}/validation_none.json && ${CHECK} info ${GUI_OUT}/validation_none.json '/training/validation_on=\"\"' '/training/validation_success=[]' /training_done=30")

# Side by side on a kept training episode: G on "training ep 1" runs the mid levels and the
# shipped policy's tuned fixed set on that episode's trial (the training's seed mixed with the
# episode: the mid-level ghost is run_fixed_episode's run of it, frame for frame), drawn beside
# its replay, with columns "training ep 1", "fixed (mid levels)", "tuned fixed" cut at the frame
# shown. With a policy that keeps no tuned set, the notice says why there is no tuned ghost.
sfgm_gui_script(training_ghosts.script ${GUI_OUT}/training_ghosts.script OUT_DIR ${GUI_OUT})
sfgm_gui_test(gui_training_ghosts
  "rm -f ${GUI_OUT}/training_ghosts.json && { ${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --policy ${POLICY} --train-episodes 5 --tab compare --input-script ${GUI_OUT}/training_ghosts.script || test $? -eq 70; } && ${CHECK} info ${GUI_OUT}/training_ghosts.json /source=\\\"episode\\\" /episode=0 /cursor=40 '/ghost_trial/label~training ep 1 ' /ghost_trial/in_view=true '/ghosts/0/source=\"fixed (mid levels)\"' '/ghosts/1/source=\"tuned fixed\"' /ghosts/0/frame_index=40 '/ghosts/1/status!=\"running\"' '/legend~ghost: tuned fixed' '/compare_headers/0/name=\"training ep 1\"' '/compare_headers/1/name=\"fixed (mid levels)\"' '/compare_headers/2/name=\"tuned fixed\"' /compare_frames=41 '/notice~side by side on training ep 1: fixed (mid levels) and tuned fixed' && ${CHECK} ghost_is_trial ${GUI_OUT}/training_ghosts.json 0 ${SCENARIOS}/test_narrow.json 1 0 && ${CHECK} ghost_drawn ${GUI_OUT}/training_ghosts.png ${GUI_OUT}/training_ghosts.json 0 drawn && ${CHECK} ghost_drawn ${GUI_OUT}/training_ghosts.png ${GUI_OUT}/training_ghosts.json 1 drawn && ${SFGM_CLI} train ${SCENARIOS}/test_narrow.json --episodes 2 --no-tune-baseline --out ${GUI_OUT}/untuned.policy >/dev/null && rm -f ${GUI_OUT}/training_ghosts.json && { ${X} ${STUDIO} ${SCENARIOS}/test_narrow.json --no-settings --policy ${GUI_OUT}/untuned.policy --train-episodes 5 --tab compare --input-script ${GUI_OUT}/training_ghosts.script || test $? -eq 70; } && ${CHECK} info ${GUI_OUT}/training_ghosts.json '/ghosts/0/source=\"fixed (mid levels)\"' '/compare_headers/1/name=\"fixed (mid levels)\"' '/notice~no tuned ghost: the policy has no tuned set (side by side on training ep 1: fixed (mid levels))'")
