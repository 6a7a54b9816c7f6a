# Unit tests mirror the source tree; integration tests run the stack end to end.
add_library(toponav_test_support STATIC support/alloc_counter.cc)
target_include_directories(toponav_test_support PUBLIC ${CMAKE_SOURCE_DIR})

# toponav_test(NAME LIBS lib... SOURCES file...): one GoogleTest binary. Most link the robot's
# path only (toponav_app or below); the benchmark tests link toponav_bench (and so PCL).
function(toponav_test name)
  cmake_parse_arguments(T "" "" "LIBS;SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${TOPONAV_VIEW_app} ${CMAKE_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${TOPONAV_WARNINGS})
  target_compile_definitions(${name} PRIVATE TOPONAV_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             TOPONAV_SHARED_DIR="${TOPONAV_SHARED_DIR}")
  target_link_libraries(${name} PRIVATE ${T_LIBS} toponav_test_support GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

include(GoogleTest)
toponav_test(exec_test LIBS toponav_log SOURCES exec/atomic_file_test.cc exec/executive_test.cc exec/histogram_test.cc
             exec/sampled_cpu_meter_test.cc
             exec/task_table_test.cc exec/byte_stream_test.cc exec/spsc_queue_test.cc)
toponav_test(hal_test LIBS toponav_app SOURCES hal/kobuki/kobuki_protocol_test.cc
             hal/kobuki/kobuki_base_test.cc hal/urg/scip_protocol_test.cc hal/sim/pty_test.cc
             hal/camera/camera_test.cc hal/sim/pgm_test.cc)
toponav_test(algorithms_test LIBS toponav_algorithms SOURCES
             algorithms/odometry/wheel_odometry_test.cc algorithms/safety/velocity_governor_test.cc
             algorithms/topomap/place_overlay_test.cc algorithms/topomap/multilevel_overlay_test.cc
             algorithms/topomap/slink_hierarchy_test.cc algorithms/topomap/route_planner_test.cc
             algorithms/topomap/hierarchy_check_test.cc algorithms/topomap/certified_search_test.cc
             algorithms/topomap/online_hierarchy_test.cc
             algorithms/navigation/covering_disks_test.cc algorithms/navigation/potential_test.cc
             algorithms/navigation/obstacle_memory_test.cc
             algorithms/navigation/reactive_navigator_test.cc
             algorithms/navigation/astar_dwa_navigator_test.cc
             algorithms/navigation/route_grid_test.cc
             algorithms/localization/scan_matcher_test.cc algorithms/localization/pose_ekf_test.cc
             algorithms/localization/appearance_test.cc algorithms/localization/global_start_test.cc
             algorithms/localization/point_hash_test.cc
             algorithms/localization/radius_cover_test.cc
             algorithms/exploration/laser_bubble_test.cc algorithms/exploration/view_directions_test.cc
             algorithms/exploration/local_decisions_test.cc
             algorithms/exploration/vantage_explorer_test.cc algorithms/exploration/explored_map_test.cc
             algorithms/exploration/scan_grid_test.cc algorithms/exploration/frontier_explorer_test.cc
             algorithms/exploration/pose_graph_test.cc
             algorithms/places/places_test.cc
             algorithms/places/visual_connectivity_test.cc)
# Every task alone on a ChannelBus (tests/support/task_harness.h), and the messages' hashes.
toponav_test(tasks_test LIBS toponav_tasks SOURCES tasks/messages_test.cc
             tasks/base/base_rx_task_test.cc tasks/base/base_tx_task_test.cc
             tasks/camera/camera_task_test.cc tasks/drive/scripted_drive_task_test.cc
             tasks/laser/laser_task_test.cc tasks/localization/camera_loc_task_test.cc
             tasks/localization/ekf_task_test.cc tasks/localization/laser_loc_task_test.cc
             tasks/localization/global_loc_task_test.cc tasks/explore/explore_task_test.cc
             tasks/monitor/monitor_task_test.cc tasks/nav/nav_task_test.cc
             tasks/nav/guide_task_test.cc tasks/nav/planner_task_test.cc tasks/safety/safety_task_test.cc
             tasks/operator/operator_task_test.cc tasks/drive/hold_task_test.cc
             tasks/explore/place_job_test.cc)
# The tasks together in the simulated stack: safety end to end, allocations, CPU budgets.
toponav_test(stack_test LIBS toponav_app toponav_survey SOURCES tasks/safety_stack_test.cc tasks/realtime_test.cc
             app/stack/task_table_test.cc app/stack/data_flow_test.cc)
toponav_test(app_test LIBS toponav_app SOURCES app/config/config_test.cc app/config/config_fields_test.cc
             app/datasets/floor_labels_test.cc
             app/mapfile/map_file_test.cc
             app/session/record_replay_test.cc app/session/outcome_test.cc
             app/session/output_folder_test.cc app/session/disk_full_test.cc)
toponav_test(bench_test LIBS toponav_bench SOURCES app/session/nav_session_test.cc
             app/bench/bench_ekf_test.cc)

# Layering: a wrong-direction include must not build (WILL_FAIL), the control must.
function(toponav_layering_test name view file expect_fail)
  add_test(NAME layering.${name}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${TOPONAV_VIEW_${view}}
                   ${CMAKE_CURRENT_SOURCE_DIR}/layering/${file})
  set_tests_properties(layering.${name} PROPERTIES WILL_FAIL ${expect_fail})
endfunction()
toponav_layering_test(algorithms_cannot_include_exec algorithms algorithms_includes_exec.cc TRUE)
toponav_layering_test(tasks_cannot_include_hal_backend tasks tasks_includes_hal_backend.cc TRUE)
toponav_layering_test(exec_cannot_include_tasks exec_core exec_includes_tasks.cc TRUE)
toponav_layering_test(tasks_may_include_their_layers tasks tasks_includes_allowed.cc FALSE)
toponav_layering_test(session_cannot_include_bench app_core session_includes_bench.cc TRUE)
toponav_layering_test(exec_core_cannot_include_log exec_core exec_includes_log.cc TRUE)

# The command line: contracts other tools rely on.
set(TOPONAV_BIN $<TARGET_FILE:toponav>)
add_test(NAME cli.help COMMAND ${TOPONAV_BIN} sim --help)
add_test(NAME cli.check_config_ok COMMAND ${TOPONAV_BIN} check-config ${CMAKE_SOURCE_DIR}/config/kobuki.yaml)
add_test(NAME cli.check_config_bad_exits_2
         COMMAND sh -c "printf 'robot:\\n  max_speed_mps: 9\\n' > bad.yaml; ${TOPONAV_BIN} check-config bad.yaml; test $? -eq 2")
add_test(NAME cli.over_budget_table_exits_2
         COMMAND sh -c "printf 'tasks:\\n  safety: {budget_us: 15900}\\n' > over.yaml; ${TOPONAV_BIN} sim --config over.yaml --out o --overwrite 2>err_over.txt; rc=$?; grep -q 'frame 0' err_over.txt && grep -q safety err_over.txt && test $rc -eq 2")
add_test(NAME cli.sim_record_replay_verify
         COMMAND sh -c "${TOPONAV_BIN} sim --out cli_sim --overwrite --duration-s 5 --record >/dev/null && ${TOPONAV_BIN} replay cli_sim/run.bag --verify | grep -q '^run_hash '")
add_test(NAME cli.unknown_option_exits_2
         COMMAND sh -c "${TOPONAV_BIN} sim --no-such-flag; test $? -eq 2")
set_tests_properties(cli.check_config_bad_exits_2 cli.over_budget_table_exits_2
  cli.sim_record_replay_verify cli.unknown_option_exits_2 PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# Every subcommand against every class of bad input (docs/bad_inputs.md): exit 2, the file named.
add_test(NAME cli.bad_inputs_exit_2_naming_the_file
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_inputs.sh ${TOPONAV_BIN} ${CMAKE_SOURCE_DIR})
set_tests_properties(cli.bad_inputs_exit_2_naming_the_file PROPERTIES TIMEOUT 300)
# check-config checks the table sim runs: an unwired or unschedulable one is refused by both.
add_test(NAME cli.check_config_as_sim_with_a_scenario
         COMMAND sh -c "printf 'world: ${CMAKE_SOURCE_DIR}/config/worlds/two_rooms.yaml\\nstart: {x: 1, y: 1}\\nmission: {kind: map, map: m.tpm, route_to: {x: 1, y: 1}}\\n' > on_map.yaml && ${TOPONAV_BIN} check-config ${CMAKE_SOURCE_DIR}/config/kobuki.yaml --scenario on_map.yaml | grep -q '^planner ' && ${TOPONAV_BIN} check-config ${CMAKE_SOURCE_DIR}/config/kobuki.yaml --scenario ${CMAKE_SOURCE_DIR}/config/scenarios/demo.yaml > goals_nomap.txt && grep -q '^laser_loc ' goals_nomap.txt && grep -q '^ekf ' goals_nomap.txt && ! grep -q '^planner ' goals_nomap.txt && ! ${TOPONAV_BIN} check-config ${CMAKE_SOURCE_DIR}/config/thesis_baseline.yaml --scenario ${CMAKE_SOURCE_DIR}/config/scenarios/demo.yaml | grep -qE '^(planner|ekf|laser_loc) ' && printf 'localization: {enabled: true}\\ndevices:\\n  camera: {enabled: false}\\n' > loc_nocam.yaml && ${TOPONAV_BIN} check-config loc_nocam.yaml --scenario on_map.yaml | grep -q '^ekf '")
set_tests_properties(cli.check_config_as_sim_with_a_scenario PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# Formatting is part of the build's contract (.clang-format at the root).
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE TOPONAV_FORMATTED CONFIGURE_DEPENDS
       ${CMAKE_SOURCE_DIR}/exec/*.h ${CMAKE_SOURCE_DIR}/exec/*.cc
       ${CMAKE_SOURCE_DIR}/hal/*.h ${CMAKE_SOURCE_DIR}/hal/*.cc
       ${CMAKE_SOURCE_DIR}/tasks/*.h ${CMAKE_SOURCE_DIR}/tasks/*.cc
       ${CMAKE_SOURCE_DIR}/algorithms/*.h ${CMAKE_SOURCE_DIR}/algorithms/*.cc
       ${CMAKE_SOURCE_DIR}/tests/*.h ${CMAKE_SOURCE_DIR}/tests/*.cc)
  add_test(NAME format.clang_format COMMAND ${CLANG_FORMAT} --dry-run --Werror ${TOPONAV_FORMATTED})
endif()
# Small units: no function outside tests over 80 lines (clang-tidy's readability-function-size),
# no file over 400 (scripts/size_guard.sh lists the offenders). One job: it runs beside the rest.
add_test(NAME style.size_guard
         COMMAND env JOBS=1 bash ${CMAKE_SOURCE_DIR}/scripts/size_guard.sh ${CMAKE_BINARY_DIR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# Every world format loads and runs in `toponav sim` (shared public data, read in place).
add_test(NAME sim.world_map_server
         COMMAND ${TOPONAV_BIN} sim --world ${CMAKE_SOURCE_DIR}/config/worlds/two_rooms.yaml --out w_ms --overwrite --duration-s 10)
add_test(NAME sim.world_movingai
         COMMAND ${TOPONAV_BIN} sim --world ${TOPONAV_SHARED_DIR}/data/movingai/arena.map --out w_mai --overwrite --duration-s 10)
# 10 s is too short for BARN's course: the run ends by its time limit and says so (exit 1).
# bench nav on a BARN world: both challenge scores, each within its rule's bound, from one run;
# and scripts/bench_nav_tables.py prints them.
add_test(NAME nav.bench_barn_both_scores
         COMMAND sh -c "mkdir -p barn_docs && ${TOPONAV_BIN} bench nav --world ${TOPONAV_SHARED_DIR}/data/barn/worlds_sample/world_0.world --planner both --json --out w_barn_bench > barn_docs/world_0.json && python3 -c 'import json,sys; rs=json.load(open(\"barn_docs/world_0.json\"))[\"runs\"]; b=[r[\"barn\"] for r in rs]; sys.exit(0 if any(x[\"success\"] for x in b) and all(0 <= x[\"score_2022\"] <= 0.25 and x[\"score_2022\"] <= x[\"score\"] <= 0.5 and (x[\"score\"] > 0) == x[\"success\"] for x in b) else 1)' && python3 ${CMAKE_SOURCE_DIR}/scripts/bench_nav_tables.py barn_docs | grep -Eq '^[|] reactive [|] 1 [|] [01][.]000 [|] 0[.]000 [|].*[|] 0[.][0-9]{4} [|] 0[.][0-9]{4} [|]'")
set_tests_properties(nav.bench_barn_both_scores PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME sim.world_barn
         COMMAND sh -c "${TOPONAV_BIN} sim --world ${TOPONAV_SHARED_DIR}/data/barn/worlds_sample/world_0.world --out w_barn --overwrite --duration-s 10 > w_barn.log; rc=$?; test $rc -eq 1 && grep -q '^outcome: time_limit (exit 1): the time limit (10 s)' w_barn.log")
# A real building: a COLD floor, whose map_server image is an 8-bit PNG (100 m x 100 m at 2 cm).
add_test(NAME sim.world_cold_png
         COMMAND ${TOPONAV_BIN} sim --world ${TOPONAV_SHARED_DIR}/data/floorplans/cold/Freiburg/seq1/map.yaml --out w_cold --overwrite --duration-s 5)
add_test(NAME sim.demo_scenario_reaches_every_goal_without_collision
         COMMAND sh -c "${TOPONAV_BIN} sim --config ${CMAKE_SOURCE_DIR}/config/kobuki.yaml --scenario ${CMAKE_SOURCE_DIR}/config/scenarios/demo.yaml --out w_demo --overwrite --record | grep -q 'goals 10/10, collisions 0' && ${TOPONAV_BIN} replay w_demo/run.bag --verify >/dev/null")
# No mission localizes on ground truth: with goals but no map, localization stays off and says so
# (no laser_loc, camera_loc or ekf row; no localization section), and the goals are driven on
# odometry.
# Keyframes off (as the thesis ran it) and no map: no localization, and the run says so.
add_test(NAME sim.without_a_map_no_localization_and_it_says_so
         COMMAND sh -c "${TOPONAV_BIN} sim --config ${CMAKE_SOURCE_DIR}/config/thesis_baseline.yaml --scenario ${CMAKE_SOURCE_DIR}/config/scenarios/demo.yaml --duration-s 3 --out w_nomap --overwrite 2>&1 | grep -q 'localization is off, driving on odometry' && python3 -c 'import json,sys; d=json.load(open(\"w_nomap/summary.json\")); names=[t[\"name\"] for t in d[\"tasks\"]]; sys.exit(0 if \"localization\" not in d and not set(names) & {\"laser_loc\", \"camera_loc\", \"ekf\"} and \"drive\" in names else 1)'")
set_tests_properties(sim.without_a_map_no_localization_and_it_says_so PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME sim.goal_inside_obstacle_exits_2
         COMMAND sh -c "printf 'world: ${CMAKE_SOURCE_DIR}/config/worlds/two_rooms.yaml\\nstart: {x: 1, y: 1}\\ngoals: [{x: 5.0, y: 1.0}]\\n' > bad_goal.yaml; ${TOPONAV_BIN} sim --scenario bad_goal.yaml --out w_bad_goal --overwrite 2>err_goal.txt; rc=$?; grep -q 'goals\\[0\\]' err_goal.txt && test $rc -eq 2")
add_test(NAME sim.bad_scenario_key_exits_2
         COMMAND sh -c "printf 'world: x.yaml\\nstrat: {x: 1, y: 1}\\n' > bad_key.yaml; ${TOPONAV_BIN} sim --scenario bad_key.yaml --out w_bad_key --overwrite 2>err2.txt; rc=$?; grep -q 'bad_key.yaml:2' err2.txt && test $rc -eq 2")
# A building the robot has not mapped (COLD Saarbrücken seq1, 4 goals in other rooms): the guide's
# route gets it to at least 3 (without the guide: 1), with no collision.
# Places learned online on the robot's own exploration of the two rooms, scored against their
# labels frame by frame: the rooms are found (boundary recall 1.0 on this world), a revisit is
# recognized, and a bad pair of options exits 2.
add_test(NAME places.bench_explore_scores_the_online_places
         COMMAND sh -c "${TOPONAV_BIN} bench places --world ${CMAKE_SOURCE_DIR}/config/worlds/two_rooms.yaml --labels ${CMAKE_SOURCE_DIR}/config/worlds/two_rooms.labels.json --explore --config ${CMAKE_SOURCE_DIR}/config/kobuki.yaml --out w_places_explore --json | python3 -c 'import json,sys; d=json.load(sys.stdin); ok=d[\"explore\"] and d[\"rooms_visited\"] >= 2 and d[\"boundary_recall\"] > 0.5 and d[\"recognized\"] >= 1 and d[\"added_in_place\"] >= 1; sys.exit(0 if ok else 1)' && { ${TOPONAV_BIN} bench places --world x.yaml --labels y.json 2>/dev/null; test $? -eq 2; }")
set_tests_properties(places.bench_explore_scores_the_online_places PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# A building tour (a tuning floor) with the default config: keyframe localization and the guide.
add_test(NAME nav.building_tour_with_guide
         COMMAND sh -c "${TOPONAV_BIN} sim --scenario ${CMAKE_SOURCE_DIR}/config/scenarios/buildings/cold_freiburg_seq3.yaml --duration-s 400 --out w_building --overwrite | grep -Eq 'goals 1[23]/13, collisions 0'")
set_tests_properties(nav.building_tour_with_guide PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# Exploration from nothing (thesis chapter 3) with each method, recorded and replayed.
foreach(method vantage frontier)
  add_test(NAME explore.two_rooms_${method}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/explore_mission.sh ${TOPONAV_BIN}
                   ${CMAKE_SOURCE_DIR}/config/worlds/two_rooms.yaml ${method} w_explore_${method})
  set_tests_properties(explore.two_rooms_${method} PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
# Installing on the laptop: the .deb holds the binary, the udev rules, the unit and the config,
# and depends on the Debian packages of the libraries the binary links. (cpack packs the built
# tree; it does not build, so the test never relinks a binary another test is running.)
add_test(NAME package.deb_holds_binary_rules_unit_and_config
         COMMAND sh -c "rm -rf package && cpack --config ${CMAKE_BINARY_DIR}/CPackConfig.cmake -B package > package.log 2>&1 && deb=$(ls package/toponav_*.deb) && dpkg-deb -c $deb > deb_files.txt && grep -q ' ./usr/bin/toponav$' deb_files.txt && grep -q ' ./lib/udev/rules.d/60-toponav.rules$' deb_files.txt && grep -q ' ./lib/systemd/system/toponav.service$' deb_files.txt && grep -q ' ./usr/share/toponav/config/kobuki.yaml$' deb_files.txt && dpkg-deb -f $deb Depends | grep -q libserial1")
set_tests_properties(package.deb_holds_binary_rules_unit_and_config PROPERTIES
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} TIMEOUT 300)
# Hardware in the loop in real time: hold without a mission, explore and save, route on the map.
# Runs tell the truth (issue 35): outcomes and exit codes, one run per output folder, goals in
# the frame they were given in, labels of another floor refused, the command line's hints.
add_test(NAME cli.outcomes_and_output_folders
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/outcomes.sh ${TOPONAV_BIN} ${CMAKE_SOURCE_DIR} outcomes)
# Faults of the laptop itself (issue 38): full disks (tmpfs), a removed or read-only folder,
# SIGINT / SIGTERM / SIGHUP, a device unplugged while the disk is full; for sim and run.
add_test(NAME faults.laptop_fault_matrix
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/fault_matrix.sh ${TOPONAV_BIN} fault_matrix)
set_tests_properties(faults.laptop_fault_matrix PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
add_test(NAME hil.missions_against_emulated_robot
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/hil_mission.sh ${TOPONAV_BIN} hil_mission)
set_tests_properties(hil.missions_against_emulated_robot PROPERTIES
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} TIMEOUT 150)
# The whole mission: explore, save the map file, inspect it, then localize and tour on it.
add_test(NAME mission.explore_save_then_tour_on_the_map
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/map_mission.sh ${TOPONAV_BIN} ${CMAKE_SOURCE_DIR}
                 w_map_mission)
set_tests_properties(mission.explore_save_then_tour_on_the_map PROPERTIES
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# A map run with no --map-start: the robot finds itself, or says why it cannot (ambiguous).
add_test(NAME mission.global_start_finds_the_robot_or_rejects_an_ambiguous_room
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/global_start.sh ${TOPONAV_BIN} ${CMAKE_SOURCE_DIR}
                 w_global_start)
set_tests_properties(mission.global_start_finds_the_robot_or_rejects_an_ambiguous_room PROPERTIES
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(sim.world_map_server sim.world_movingai sim.world_barn sim.world_cold_png
  sim.demo_scenario_reaches_every_goal_without_collision sim.goal_inside_obstacle_exits_2
  sim.bad_scenario_key_exits_2 PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# `toponav decode`: the protocol vectors and the real URG-04LX capture.
add_test(NAME decode.kobuki_vectors
         COMMAND sh -c "${TOPONAV_BIN} decode kobuki ${CMAKE_CURRENT_SOURCE_DIR}/data/kobuki_capture.bin > k.jsonl && test $(wc -l < k.jsonl) -eq 5 && grep -q '\"offset\":2}' k.jsonl && grep -q '\"timestamp_ms\":59584' k.jsonl && grep -q '\"angle_deg\":90.0' k.jsonl && grep -q '\"base_control\":{\"radius_mm\":0,\"speed_mm_s\":100},\"offset\":83' k.jsonl && grep -q '\"error\":\"checksum\",\"offset\":93' k.jsonl && grep -q '\"gyro_dps\":\\[\\[0.175,0.0875,2.625\\]' k.jsonl")
add_test(NAME decode.scip_real_capture
         COMMAND sh -c "${TOPONAV_BIN} decode scip ${TOPONAV_SHARED_DIR}/data/hokuyo_scip2/urg04lx_ug01_GD0044072501_capture_A.txt | grep -q '\"command\":\"GD0044072501\",\"offset\":0,\"ranges_mm\":\\[6,6,6,4190,'")
add_test(NAME decode.unreadable_file_exits_2 COMMAND sh -c "${TOPONAV_BIN} decode scip /nonexistent/capture; test $? -eq 2")
set_tests_properties(decode.kobuki_vectors PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# Fuzzing the decoders and the file loaders (config, scenario and worlds, bags) for a bounded
# time each (clang-14 libFuzzer, ASan + UBSan).
find_program(CLANGXX_14 clang++-14)
if(CLANGXX_14)
  add_test(NAME fuzz.decoders_and_loaders COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh 12 ${CMAKE_BINARY_DIR}/fuzz
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(fuzz.decoders_and_loaders PROPERTIES TIMEOUT 420)
endif()

# Hardware in the loop: `toponav run` (monotonic clock, libserial, real-time path) against the
# simulated robot behind pseudo-terminals (`toponav emulate`), in real time for a few seconds.
add_test(NAME hil.run_against_emulated_robot
         COMMAND sh -c "rm -rf hil && mkdir -p hil && printf 'devices:\\n  base: {port: hil/emu/kobuki}\\n  laser_front: {port: hil/emu/laser_front}\\n  laser_rear: {port: hil/emu/laser_rear}\\n  camera: {enabled: false}\\n' > hil/robot.yaml && (${TOPONAV_BIN} emulate --dir hil/emu --duration-s 7 > hil/emu.log 2>&1 &) && sleep 1 && ${TOPONAV_BIN} run --config hil/robot.yaml --duration-s 3 --out hil/out --record > hil/run.log 2>&1 && grep -q '\"frames\": 150' hil/out/summary.json && ${TOPONAV_BIN} replay hil/out/run.bag --verify > hil/replay.log && wait")
set_tests_properties(hil.run_against_emulated_robot PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} TIMEOUT 60)

# Hierarchical route search: the graph generator, the route command and the exactness on
# Moving AI problems (the .scen optimal lengths).
add_test(NAME hier.gen_graph_route_json
         COMMAND sh -c "${TOPONAV_BIN} gen-graph --nodes 1459 --seed 2 --out hier_g > /dev/null && ${TOPONAV_BIN} route --gr hier_g.gr --co hier_g.co --places hier_g.places.txt --from 1 --to 1200 --method exact --json > r_exact.json && ${TOPONAV_BIN} route --gr hier_g.gr --co hier_g.co --places hier_g.places.txt --from 1 --to 1200 --method dijkstra --json > r_dij.json && grep -q '\"nodes\":\\[1,' r_exact.json && test \"$(grep -o '\"cost\":[0-9.]*' r_exact.json)\" = \"$(grep -o '\"cost\":[0-9.]*' r_dij.json)\"")
# The last place is added incrementally before the queries; the exact mode must stay exact.
add_test(NAME hier.bench_after_adding_a_place_exact_is_exact
         COMMAND sh -c "${TOPONAV_BIN} bench hier --generate 3000 --random 200 --seed 4 --json | grep -q '\"exact_fraction\":1.0,\"gap_max\":0.0,\"gap_mean\":0.0,\"gap_p99\":0.0,\"name\":\"exact\"'")
add_test(NAME hier.bad_graph_line_exits_2
         COMMAND sh -c "printf 'p sp 2 1\\na 1 3 5\\n' > bad.gr; ${TOPONAV_BIN} route --gr bad.gr --from 1 --to 2 2>err_gr.txt; rc=$?; grep -q 'bad.gr:2' err_gr.txt && test $rc -eq 2")
add_test(NAME hier.negative_cost_exits_2
         COMMAND sh -c "printf 'p sp 2 1\\na 1 2 -5\\n' > neg.gr; ${TOPONAV_BIN} route --gr neg.gr --from 1 --to 2; test $? -eq 2")
add_test(NAME hier.no_route_exits_1
         COMMAND sh -c "printf 'p sp 2 1\\na 1 2 5\\n' > one.gr; ${TOPONAV_BIN} route --gr one.gr --from 2 --to 1; test $? -eq 1")
add_test(NAME hier.movingai_arena_exact_matches_every_optimal_length
         COMMAND sh -c "${TOPONAV_BIN} bench hier --movingai ${TOPONAV_SHARED_DIR}/data/movingai/arena.map --scen ${TOPONAV_SHARED_DIR}/data/movingai/arena.map.scen --json | grep -q '\"movingai_exact_matches\":160,\"movingai_problems\":160'")
set_tests_properties(hier.gen_graph_route_json hier.bad_graph_line_exits_2 hier.negative_cost_exits_2
  hier.no_route_exits_1 PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME hier.bench_writes_pictures
         COMMAND sh -c "mkdir -p hier_png && ${TOPONAV_BIN} bench hier --generate 3000 --random 20 --png hier_png --json | grep -q '\"levels\":\\[' && test -s hier_png/dendrogram.png && test -s hier_png/levels.png")
set_tests_properties(hier.bench_writes_pictures PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# A* + DWA with its A* on the drive task's worker: the plans are taken at a fixed release, so a
# recorded run replays bit-exact whatever the worker's speed.
add_test(NAME cli.astar_on_worker_replays_bit_exact
         COMMAND sh -c "printf 'nav:\\n  controller: astar-dwa\\n  astar_on_worker: true\\n' > aw.yaml && ${TOPONAV_BIN} sim --config aw.yaml --scenario ${CMAKE_SOURCE_DIR}/config/scenarios/nav/place1_sparse1.yaml --out w_aw --overwrite --record --duration-s 40 | grep -q 'goals [1-3]/3' && ${TOPONAV_BIN} replay w_aw/run.bag --verify > /dev/null")

# Keyframe localization (no map): the robot localizes on its own scans, replays bit-exact, and
# the map pose stays within centimetres of the truth on the demo's tour.
add_test(NAME cli.keyframe_localization_replays_bit_exact
         COMMAND sh -c "printf 'localization:\\n  enabled: true\\n  keyframes: true\\n' > kf.yaml && ${TOPONAV_BIN} sim --config kf.yaml --scenario ${CMAKE_SOURCE_DIR}/config/scenarios/demo.yaml --out w_kf --overwrite --record --duration-s 60 > /dev/null; test $? -eq 1 && grep -q '\"outcome\": \"time_limit\"' w_kf/summary.json && ${TOPONAV_BIN} replay w_kf/run.bag --verify > /dev/null && python3 -c 'import json,sys; l=json.load(open(\"w_kf/summary.json\"))[\"localization\"]; sys.exit(0 if l[\"keyframes\"][\"nodes\"] >= 5 and l[\"error_m_mean\"] < 0.03 and l[\"fused\"] > 100 else 1)'")

# Localization on real data: the EKF on the shared bag ends within robot_localization's
# tolerance of its end position; the laser pose correction recovers most Intel pairs and beats
# PCL's ICP there; the BreezySLAM URG-04LX log loads and matches; bad logs exit 2.
add_test(NAME loc.ekf_bag_matches_robot_localization
         COMMAND sh -c "${TOPONAV_BIN} bench ekf --bag ${TOPONAV_SHARED_DIR}/data/ekf_odom_imu_bags/robot_localization_test2_jackal.bag --expect 1.0206 3.4292 --json | python3 -c 'import json,sys; d=json.load(sys.stdin); sys.exit(0 if d[\"distance_to_expected_m\"] < 0.1383 and d[\"steps\"] > 1000 else 1)'")
add_test(NAME loc.scan_match_intel_pairs
         COMMAND sh -c "${TOPONAV_BIN} bench scan-match --carmen ${TOPONAV_SHARED_DIR}/data/carmen_corrected_logs/intel-corrected.log.gz --max-pairs 60 --seed 3 --json 2>/dev/null | python3 -c 'import json,sys; m={x[\"name\"]: x for x in json.load(sys.stdin)[\"methods\"]}; ok=m[\"disk-irls\"][\"success_rate\"] >= 0.9 and m[\"disk-ceres\"][\"success_rate\"] >= 0.9 and m[\"disk-irls\"][\"trans_error_m_mean\"] < m[\"pcl-icp\"][\"trans_error_m_mean\"]; sys.exit(0 if ok else 1)'")
add_test(NAME loc.scan_match_breezyslam_runs
         COMMAND sh -c "${TOPONAV_BIN} bench scan-match --breezyslam ${TOPONAV_SHARED_DIR}/data/breezyslam_urg04lx/exp1.dat --max-pairs 20 --json 2>/dev/null | grep -q '\"name\":\"pcl-icp\"'")
add_test(NAME loc.scan_match_bad_log_exits_2
         COMMAND sh -c "printf 'FLASER 3 1.0 2.0\\n' > bad.log; ${TOPONAV_BIN} bench scan-match --carmen bad.log --json 2>err_sm.txt; rc=$?; grep -q 'bad.log:1' err_sm.txt && test $rc -eq 2")
# Navigation: the V-shaped trap of thesis figure 2.6(c), every goal, no collision, both planners
# in the same run.
add_test(NAME nav.bench_v_trap_reactive_succeeds
         COMMAND sh -c "${TOPONAV_BIN} bench nav --scenario ${CMAKE_SOURCE_DIR}/config/scenarios/nav/place1_dense3.yaml --out nav_v --json | python3 -c 'import json,sys; r={x[\"planner\"]: x for x in json.load(sys.stdin)[\"runs\"]}; sys.exit(0 if r[\"reactive\"][\"success\"] and r[\"reactive\"][\"collisions\"] == 0 and \"astar-dwa\" in r else 1)'")
# Places along a real robot's node sequence (a tuning-split floor): the stream is cut into places,
# revisits are recognized, the picture is written.
set(TOPONAV_COLD ${TOPONAV_SHARED_DIR}/data/floorplans)
add_test(NAME places.bench_cold_freiburg_seq1
         COMMAND sh -c "${TOPONAV_BIN} bench places --world ${TOPONAV_COLD}/cold/Freiburg/seq1/map.yaml --labels ${TOPONAV_COLD}/cold/Freiburg/seq1/labels.json --topomap ${TOPONAV_COLD}/cold_topomaps/Freiburg/seq1_cloudy1/nodes.dat --png places.png --json | python3 -c 'import json,sys; d=json.load(sys.stdin); ok=d[\"nodes\"] == 88 and d[\"places_detected\"] >= 3 and d[\"learned\"] < d[\"places_detected\"] and d[\"recognized\"] > 0 and d[\"boundary_f1\"] > 0.3; sys.exit(0 if ok else 1)' && test -s places.png")
set_tests_properties(places.bench_cold_freiburg_seq1 PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# A real floor's graph for the hierarchy: nodes in the labelled rooms, the rooms its places, and
# the exact search over it agrees with Dijkstra.
add_test(NAME hier.gen_graph_from_cold_floor
         COMMAND sh -c "${TOPONAV_BIN} gen-graph --from-map ${TOPONAV_COLD}/cold/Freiburg/seq1/map.yaml --labels ${TOPONAV_COLD}/cold/Freiburg/seq1/labels.json --out cold_f1 | grep -q '9 places' && ${TOPONAV_BIN} bench hier --gr cold_f1.gr --co cold_f1.co --places cold_f1.places.txt --random 50 --json | python3 -c 'import json,sys; d=json.load(sys.stdin); m={x[\"name\"]: x for x in d[\"methods\"]}; sys.exit(0 if d[\"nodes\"] > 300 and d[\"places\"] == 9 and m[\"exact\"][\"gap_max\"] == 0 and m[\"certified\"][\"gap_max\"] <= 0.05 + 1e-9 and d[\"certified\"][\"queries\"] == 50 and len(d[\"levels\"]) >= 2 else 1)'")
set_tests_properties(hier.gen_graph_from_cold_floor PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(loc.ekf_bag_matches_robot_localization loc.scan_match_intel_pairs
  loc.scan_match_breezyslam_runs loc.scan_match_bad_log_exits_2 nav.bench_v_trap_reactive_succeeds
  PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# The main job's localization, as scripts/demo.sh runs it: the robot explores the built-in world
# (rooms painted apart), then localizes on the map it saved (no start pose, no ground truth) over
# the demo tour; the fused map pose stays within 2 cm / 0.01 rad of the truth on average, and the
# tour replays bit for bit.
add_test(NAME loc.demo_tour_on_the_explored_map_fused_error
         COMMAND sh -c "${TOPONAV_BIN} sim --config ${CMAKE_SOURCE_DIR}/config/kobuki.yaml --world ${CMAKE_SOURCE_DIR}/config/worlds/two_rooms.yaml --labels ${CMAKE_SOURCE_DIR}/config/worlds/two_rooms.labels.json --mission explore --save-map w_loc_map.tpm --out w_loc_explore --overwrite > /dev/null && ${TOPONAV_BIN} sim --config ${CMAKE_SOURCE_DIR}/config/kobuki.yaml --scenario ${CMAKE_SOURCE_DIR}/config/scenarios/demo.yaml --labels ${CMAKE_SOURCE_DIR}/config/worlds/two_rooms.labels.json --map w_loc_map.tpm --goals ${CMAKE_SOURCE_DIR}/config/scenarios/demo_tour.yaml --duration-s 300 --out w_loc --overwrite --record > /dev/null && ${TOPONAV_BIN} replay w_loc/run.bag --verify > /dev/null && python3 -c 'import json,sys; l=json.load(open(\"w_loc/summary.json\"))[\"localization\"]; sys.exit(0 if l[\"error_m_mean\"] < 0.02 and l[\"error_rad_mean\"] < 0.01 and l[\"fused\"] > 100 else 1)'")
set_tests_properties(loc.demo_tour_on_the_explored_map_fused_error PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The ROS 1 bridge (`--ros`), against a private master: a C++ peer node (C++17, ROS headers)
# receives the topics, sends a goal and sees the robot arrive; the run replays to its hash; a
# killed master costs no frame and the bridge registers again with the next one.
# RViz's view: every topic's frame reaches the fixed frame `map` (tf2), exploring and on a map.
add_test(NAME ros.every_frame_resolves_to_map
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/ros_tf.sh ${TOPONAV_BIN} ${CMAKE_SOURCE_DIR} w_ros_tf)
set_tests_properties(ros.every_frame_resolves_to_map PROPERTIES TIMEOUT 300)
add_executable(ros_peer ros/ros_peer.cc)
set_target_properties(ros_peer PROPERTIES CXX_STANDARD 17)
target_compile_options(ros_peer PRIVATE -Wall -Wextra -Werror)
target_link_libraries(ros_peer PRIVATE PkgConfig::ROS1)
add_test(NAME ros.bridge_goal_replay_and_master_kill
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/ros_bridge.sh ${TOPONAV_BIN}
                 $<TARGET_FILE:ros_peer> ${CMAKE_SOURCE_DIR} w_ros_bridge)
# Paced at the wall clock: alone, so that another test's load cannot make a frame late.
set_tests_properties(ros.bridge_goal_replay_and_master_kill PROPERTIES
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} TIMEOUT 240 RUN_SERIAL TRUE)
