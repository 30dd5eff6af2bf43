# End-to-end checks of the stillpoint program: exit codes and error messages.
set(take "${PROJECT_SOURCE_DIR}/tests/data/cmu_131_01_start_walk_stop.bvh")
set(script "${CMAKE_CURRENT_SOURCE_DIR}/expect_cli.cmake")

function(cli_test name code)
  cmake_parse_arguments(T "" "ERR;OUT;INPUT;NAME" "ARGS;ENV" ${ARGN})
  string(REPLACE ";" "|" args "${T_ARGS}")
  set(defs -DEXE=$<TARGET_FILE:stillpoint> "-DARGS=${args}" -DCODE=${code}
      -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name})
  if(T_ERR)
    list(APPEND defs "-DERR_REGEX=${T_ERR}")
  endif()
  if(T_OUT)
    list(APPEND defs "-DOUT_REGEX=${T_OUT}")
  endif()
  if(DEFINED T_INPUT)
    list(APPEND defs "-DINPUT_TEXT=${T_INPUT}")
  endif()
  if(T_NAME)
    list(APPEND defs "-DINPUT_NAME=${T_NAME}")
  endif()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} -E env ${T_ENV} ${CMAKE_COMMAND} ${defs}
                                    -P ${script})
endfunction()

set(header "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n}\nMOTION\n")

cli_test(info_text 0 ARGS info ${take} OUT "frames:   994")
cli_test(info_json 0 ARGS info --format json ${take} OUT "\"frames\":994,\"file_first_frame\":0,\"fps\":120.0")
cli_test(detect_runs 0 ARGS detect ${take} OUT "cmu")
cli_test(detect_keep_implied 0 ARGS detect --references all --keep-implied ${take}
         OUT "references all, objects all, implied constraints kept\n.*summary   3877 constraints")
cli_test(detect_both_directions 0 ARGS detect --both-directions ${take}
         OUT "swept forward and backward in time\n.*summary   555 constraints")
cli_test(detect_both_directions_json 0 ARGS detect --both-directions --format json ${take}
         OUT "\"keep_implied\":false,\"both_directions\":true")
# --c3d-events writes a C3D take's copy: a BVH take is an error naming it, and no file.
cli_test(detect_c3d_events_of_a_bvh_take 1 ARGS detect --c3d-events events.c3d ${take}
         ERR "^stillpoint: error: [^\n]*start_walk_stop.bvh: is no C3D file, expected one for --c3d-events\n?$")
# A BVH take has no gap: split at gaps, it gives the default's constraints.
cli_test(detect_split_at_gaps 0 ARGS detect --split-at-gaps ${take}
         OUT "split at gaps: constraints on measured frames only\n.*summary   401 constraints")
cli_test(detect_split_at_gaps_json 0 ARGS detect --split-at-gaps --format json ${take}
         OUT "\"both_directions\":false,\"split_at_gaps\":true")
set(blender ${PROJECT_SOURCE_DIR}/tests/data/blender)
cli_test(info_files_in_two_units 0 ARGS info ${blender}/cmu_131_01_ball_blender.fbx
         ${blender}/cmu_131_01_ball_blender.glb OUT "declares m, converted to cm")
# Blender's export of every action: three animation stacks, listed with the ones read; --clip
# picks another (by number here: ARGS are split at '|', which Blender's names hold), and a clip
# the file lacks is one line naming its clips.
set(actions ${blender}/cmu_131_01_ball_all_actions_blender.fbx)
cli_test(info_lists_clips 0 ARGS info ${actions}
         OUT "clips:    1 '[^']*BallAction', 2 '[^']*' \\(read\\), 3 'Ball.BallAction' \\(read\\)\n")
cli_test(detect_clip_by_number 0 ARGS detect --clip 1 ${actions}
         OUT "clips     1 '[^']*BallAction' \\(read\\), 2 '[^']*', 3 'Ball.BallAction' \\(read\\)\n")
cli_test(detect_json_lists_clips 0 ARGS detect --format json --clip 2 ${actions}
         OUT "\"clips\":\\[{[^]]*\"number\":3,\"name\":\"Ball.BallAction\",\"read\":true}\\]")
cli_test(clip_not_in_file 1 ARGS info --clip Run ${actions}
         ERR "^stillpoint: error: [^\n]*all_actions_blender.fbx: no animation 'Run', expected the name or the number \\(1 to 3\\) of one of its animations: '[^']*BallAction', '[^']*', 'Ball.BallAction'\n?$")
cli_test(clip_of_a_bvh_take 1 ARGS info --clip 1 ${take}
         ERR "^stillpoint: error: [^\n]*start_walk_stop.bvh: has no animation clips, expected a glTF or FBX file for --clip [^\n]*\n?$")
# A rate given in place of the file's (--fps): the reports say so, the JSON keeps the file's.
cli_test(info_fps_given 0 ARGS info --fps 60 ${take}
         OUT "fps:      60 \\(frame time 0.0166667 s; rate given, the files say 0.0083333 s per frame\\)\n")
cli_test(detect_json_fps_given 0 ARGS detect --format json --fps 60 ${take}
         OUT "\"fps\":60.0,\"frame_time\":0.016666666666666666,\"file_frame_time\":0.0083333,")
cli_test(fps_out_of_range 2 ARGS detect --fps 0 ${take}
         ERR "^stillpoint: error: --fps: Value 0 not in range [^\n]*; see stillpoint detect --help\n$")
cli_test(help 0 ARGS --help OUT "Usage")
cli_test(info_help 0 ARGS info --help OUT "Examples")
cli_test(detect_help 0 ARGS detect --help OUT "Examples")
# Usage errors are one line too, saying where the usage is told.
cli_test(no_command 2 ARGS ""
         ERR "^stillpoint: error: no command, expected info, detect, compare or batch; see stillpoint --help\n$")
cli_test(unknown_command 2 ARGS frobnicate ${take}
         ERR "^stillpoint: error: unknown command 'frobnicate', expected info, detect, compare or batch")
cli_test(unknown_option 2 ARGS detect --bogus ${take}
         ERR "^stillpoint: error: [^\n]*--bogus; see stillpoint detect --help\n$")
cli_test(bad_unit 2 ARGS info --unit furlong ${take}
         ERR "^stillpoint: error: --unit: furlong not in {m,dm,cm,mm,in,cmu}; see stillpoint info --help\n$")
cli_test(zone_radius_with_trailing_text 2 ARGS detect --zone Hips=0.1x ${take}
         ERR "--zone Hips=0.1x: expected NAME=RADIUS in metres")
cli_test(negative_threads 2 ARGS detect --threads -1 ${take}
         ERR "--threads: expected a whole number, found '-1'")
cli_test(missing_file 1 ARGS info /nonexistent/take.bvh
         ERR "^stillpoint: error: /nonexistent/take.bvh: cannot open")
cli_test(empty_file 1 ARGS info @INPUT@ INPUT "\n" ERR "input.bvh: empty file")
cli_test(not_a_number 1 ARGS info @INPUT@ INPUT "${header}Frames: 1\nFrame Time: 0.01\n1 2 abc\n"
         ERR "input.bvh:10: expected a finite number for channel 3 of 3, found 'abc'")
cli_test(nan_value 1 ARGS info @INPUT@ INPUT "${header}Frames: 1\nFrame Time: 0.01\n1 nan 2\n"
         ERR "input.bvh:10: expected a finite number")
cli_test(far_position 1 ARGS detect @INPUT@ INPUT "${header}Frames: 2\nFrame Time: 0.01\n1 2 3\n1 1e308 3\n"
         ERR "input.bvh:11: expected a position of magnitude at most 1e12 .file units. for channel 2 of 3, found '1e308'")
cli_test(zero_frame_time 1 ARGS info @INPUT@ INPUT "${header}Frames: 1\nFrame Time: 0\n1 2 3\n"
         ERR "input.bvh:9: expected a frame time from 1e-06 to 3600 seconds, found 0 \\(--fps gives the rate\\)")
cli_test(zero_frame_time_fps 0 ARGS info --fps 50 @INPUT@ INPUT "${header}Frames: 1\nFrame Time: 0\n1 2 3\n"
         OUT "fps:      50 \\(frame time 0.02 s; rate given, the files say 0 s per frame\\)\n")
cli_test(huge_frames 1 ARGS info @INPUT@
         INPUT "${header}Frames: 1099511627776\nFrame Time: 0.01\n1 2 3\n1 2 3\n1 2 3\n1 2 3\n1 2 3\n1 2 3\n1 2 3\n1 2 3\n1 2 3\n1 2 3\n"
         ERR "input.bvh:19: truncated: 'Frames: 1099511627776' .line 8. but the data ends after 10 frames")
cli_test(wrong_value_count 1 ARGS info @INPUT@ INPUT "${header}Frames: 1\nFrame Time: 0.01\n1 2\n"
         ERR "input.bvh:10: expected 3 values on this frame, found 2")
cli_test(unknown_channel 1 ARGS info @INPUT@
         INPUT "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 1 Wrotation\n}\nMOTION\n"
         ERR "input.bvh:5: unknown channel name 'Wrotation'")
cli_test(unbalanced 1 ARGS info @INPUT@ INPUT "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\nMOTION\n"
         ERR "input.bvh:5: unbalanced braces")
cli_test(clock_mismatch 1 ARGS info ${take} @INPUT@
         INPUT "${header}Frames: 1\nFrame Time: 0.01\n1 2 3\n"
         ERR "input.bvh: has 1 frames at 0.01 s per frame, expected 985 to 1004 frames at 0.0083333 s per frame")

cli_test(detect_json 0 ARGS detect --format json ${take}
         OUT "^\\{\"schema\":\"stillpoint/1\",\"take\":\\{\"files\".*\"constraints\":\\[\\{\"object\":\"[A-Za-z]+\",\"reference\":\"world\",\"kind\":\"(rigid|line|point)\",\"start\":[0-9]+,\"end\":[0-9]+")
cli_test(detect_unknown_object 2 ARGS detect --objects NoSuchBone ${take}
         ERR "unknown object 'NoSuchBone' in --objects")
cli_test(detect_objects_feet 0 ARGS detect --objects feet ${take}
         OUT "objects LeftAnkle,LeftToe,RightAnkle,RightToe\n.*LeftToe against world.*summary   [0-9]+ constraints: .* 4 pairs")
cli_test(detect_objects_feet_of_a_take_without_feet 2 ARGS detect --objects feet @INPUT@
         INPUT "${header}Frames: 2\nFrame Time: 0.01\n0 0 0\n1 0 0\n"
         ERR "^stillpoint: error: --objects feet: the take has no foot \\(no segment named with foot or ankle")
cli_test(detect_bad_tolerance 2 ARGS detect --drift-tolerance -1 ${take}
         ERR "drift tolerance must be a positive number of metres")
cli_test(detect_bad_zone 2 ARGS detect --zone LeftFoot ${take} ERR "expected NAME=RADIUS")
cli_test(detect_bad_file 1 ARGS detect @INPUT@ INPUT "HIERARCHY\nROOT A\n{\n OFFSET 0 0 0\n CHANNELS 1 Wrotation\n}\nMOTION\n"
         ERR "input.bvh:5: unknown channel name")

add_test(NAME cli.html_report_renders_in_chromium
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:stillpoint> -DTAKE=${take}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/html -P ${CMAKE_CURRENT_SOURCE_DIR}/html_report_check.cmake)
set_tests_properties(cli.html_report_renders_in_chromium PROPERTIES SKIP_REGULAR_EXPRESSION "found: skipped" TIMEOUT 180)
# The same for a take with a prop, read through the glTF helper (Blender's FBX).
add_test(NAME cli.html_report_of_a_prop_take_renders_in_chromium
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:stillpoint>
                 -DTAKE=${PROJECT_SOURCE_DIR}/tests/data/blender/cmu_131_01_ball_blender.fbx
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/html_prop -P ${CMAKE_CURRENT_SOURCE_DIR}/html_report_check.cmake)
set_tests_properties(cli.html_report_of_a_prop_take_renders_in_chromium PROPERTIES SKIP_REGULAR_EXPRESSION "found: skipped"
                     TIMEOUT 180)
# Every segment against every other: 77 of the 496 pairs have their speed tolerance raised
# by their jitter, which the settings list.
add_test(NAME cli.html_report_lists_the_raised_tolerances
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:stillpoint> -DTAKE=${take}
                 "-DARGS=--references all" -DIDS=raised
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/html_all -P ${CMAKE_CURRENT_SOURCE_DIR}/html_report_check.cmake)
set_tests_properties(cli.html_report_lists_the_raised_tolerances PROPERTIES SKIP_REGULAR_EXPRESSION "found: skipped"
                     TIMEOUT 180)
# A gait laboratory's walk with a force plate (../shared): the plate's loading beside the
# footprint over it, in the summary.
add_test(NAME cli.html_report_sets_the_force_plate_beside_the_footprints
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:stillpoint>
                 -DTAKE=${STILLPOINT_SHARED_DIR}/data/mocap/c3dorg_pyCGM2_CGM24_Walking01_events.c3d
                 -DIDS=plates -DWORK=${CMAKE_CURRENT_BINARY_DIR}/html_plates
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/html_report_check.cmake)
set_tests_properties(cli.html_report_sets_the_force_plate_beside_the_footprints PROPERTIES
                     SKIP_REGULAR_EXPRESSION "found: skipped" TIMEOUT 180)

cli_test(compare_help 0 ARGS compare --help OUT "Examples")
cli_test(batch_help 0 ARGS batch --help OUT "Examples")
cli_test(compare_bad_report 1 ARGS compare @INPUT@ @INPUT@ INPUT "not json\n"
         ERR "input.bvh: invalid JSON")
cli_test(batch_missing 1 ARGS batch /nonexistent/folder ERR "/nonexistent/folder: no such file")
# A folder of other files is an error, not a run of no takes that succeeds.
cli_test(batch_no_takes 1 ARGS batch ${CMAKE_CURRENT_BINARY_DIR}/batch_no_takes INPUT "notes\n"
         NAME notes.txt ERR "batch_no_takes: holds no .bvh, .c3d, .trc, .amc, .fbx, .glb or .gltf files, expected at least one take")
# One file twice would be two copies of every object.
cli_test(detect_file_twice 1 ARGS detect ${take} ${take}
         ERR "cmu_131_01_start_walk_stop.bvh: is given twice, expected each take file once")
cli_test(bad_glb 1 ARGS info @INPUT@ NAME take.glb INPUT "glTF not really\n"
         ERR "take.glb: cannot read as glTF")
cli_test(unsupported_type 1 ARGS info @INPUT@ NAME take.obj INPUT "x\n"
         ERR "take.obj: unsupported file type '.obj', expected .bvh, .c3d, .trc, .amc, .fbx, .glb or .gltf")
# FBX goes through the same helper as glTF.
cli_test(bad_fbx 1 ARGS info @INPUT@ NAME take.fbx INPUT "not an FBX file\n"
         ERR "^stillpoint: error: [^\n]*take.fbx: cannot read as FBX[^\n]*\n?$")
# A C3D file that is not one: one line naming the file and the byte, exit 1.
cli_test(bad_c3d 1 ARGS detect @INPUT@ NAME take.c3d INPUT "not a C3D file\n"
         ERR "^stillpoint: error: [^\n]*take.c3d: at byte 0: expected a 512-byte header[^\n]*\n?$")
# A TRC file: read (info), and a malformed one is one line naming the file, the line and
# what was expected, exit 1.
set(trc_head "PathFileType\t4\t(X/Y/Z)\ttake.trc\nDataRate\tNumFrames\tNumMarkers\tUnits\n100\t2\t1\tmm\nFrame#\tTime\tLHEE\n\t\tX1\tY1\tZ1\n\n")
cli_test(info_trc 0 ARGS info @INPUT@ NAME take.trc INPUT "${trc_head}7\t0\t1\t2\t3\n8\t0.01\t1\t2\t3\n"
         OUT "frames:   2 \\(the file numbers them from 7\\)\nfps:      100 [^\n]*\n[^\n]*\nunit:     mm [^\n]*Units of the TRC file[^\n]*\nobjects:  1\n  LHEE\n")
cli_test(bad_trc 1 ARGS detect @INPUT@ NAME take.trc INPUT "${trc_head}7\t0\t1\t2\t3\n8\t0.01\t1\tz\t3\n"
         ERR "^stillpoint: error: [^\n]*take.trc:8: LHEE's Y is 'z', expected a number, or an empty cell or NaN for a marker not seen\n?$")
string(REPLACE "100\t2\t1\tmm" "0\t2\t1\tmm" trc_zero_head "${trc_head}")
cli_test(trc_zero_rate 1 ARGS info @INPUT@ NAME take.trc INPUT "${trc_zero_head}7\t0\t1\t2\t3\n8\t0.01\t1\t2\t3\n"
         ERR "take.trc:3: DataRate is '0', expected a positive number of frames per second \\(--fps gives the rate\\)")
cli_test(trc_zero_rate_fps 0 ARGS info --fps 100 @INPUT@ NAME take.trc INPUT "${trc_zero_head}7\t0\t1\t2\t3\n8\t0.01\t1\t2\t3\n"
         OUT "fps:      100 \\(frame time 0.01 s; rate given, the files say 0 s per frame\\)\n")
# An AMC motion finds the ASF skeleton of its folder; the report names it and says the rate
# is assumed. An ASF alone, or an AMC whose skeleton lacks a bone it names, is one line, exit 1.
set(acclaim ${PROJECT_SOURCE_DIR}/tests/data/acclaim)
cli_test(info_amc 0 ARGS info ${acclaim}/leg_01.amc
         OUT "skeleton: [^\n]*acclaim/leg.asf\nframes:   2 \\(the file numbers them from 1\\)\nfps:      120 \\(frame time 0.00833333 s; no rate in the AMC files: 120 fps assumed, the CMU database's\\)\n")
cli_test(detect_amc_fps_given 0 ARGS detect --fps 60 ${acclaim}/leg_01.amc
         OUT "skeleton  [^\n]*acclaim/leg.asf\nframes    2 at 60 fps \\(0.017 s\\), numbered from 1 in the file\n")
cli_test(asf_alone 1 ARGS info ${acclaim}/leg.asf
         ERR "^stillpoint: error: [^\n]*leg.asf: is an ASF skeleton, expected an AMC motion file with it\n?$")
cli_test(bad_amc 1 ARGS detect ${acclaim}/leg.asf @INPUT@ NAME walk.amc INPUT ":FULLY-SPECIFIED\n1\nroot 0 0 0 0 0 0\nlknee 1\n"
         ERR "^stillpoint: error: [^\n]*walk.amc:4: names 'lknee', expected a frame number or a bone of [^\n]*leg.asf with dofs\n?$")
# A NaN in a glTF buffer (tests/data/invalid, written for this test) is no JSON error: the
# reader names the node and the key, and no report of NaN poses is written.
cli_test(gltf_nan_key 1 ARGS detect ${PROJECT_SOURCE_DIR}/tests/data/invalid/box_nan_translation.gltf
         ERR "^stillpoint: error: [^\n]*box_nan_translation.gltf: node 'Box': translation key 3 of 4 is not a finite number, expected finite keys\n?$")
# glTF goes through the stillpoint-gltf helper: a broken file is still one line, exit 1.
cli_test(bad_gltf 1 ARGS info @INPUT@ INPUT "not a glTF file\n" NAME input.glb
         ERR "^stillpoint: error: [^\n]*input.glb: cannot read as glTF[^\n]*\n?$")
# A glTF reader that never finishes is killed at its time limit: one line, exit 1.
cli_test(gltf_time_limit 1 ARGS info @INPUT@ INPUT "glTF" NAME input.glb
         ENV STILLPOINT_GLTF_HELPER=${CMAKE_CURRENT_SOURCE_DIR}/hanging_gltf_helper.sh
             STILLPOINT_GLTF_TIMEOUT=0.5
         ERR "input.glb: cannot read glTF: the reader took longer than 0.5 s on this file")
cli_test(threads_option 0 ARGS detect --threads 1 ${take} OUT "cmu")
# A folder is the take files in it; one without any is one line, exit 1.
cli_test(folder_without_takes 1 ARGS detect ${CMAKE_CURRENT_SOURCE_DIR}
         ERR "^stillpoint: error: [^\n]*tests/cli: is a folder without .bvh, .c3d, .trc, .amc, .fbx, .glb or .gltf files, expected a take\n?$")
cli_test(folder_of_one_take 0 ARGS info ${PROJECT_SOURCE_DIR}/tests/data OUT "frames:   994")
cli_test(batch_one_file_per_take 0 ARGS batch --one-file-per-take ${take}
         ERR "1 take, 1 ok, 0 failed")
