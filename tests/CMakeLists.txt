# Cross-library tests: the layering rule, the CLI's contract and the
# determinism of whole runs.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/cmake/expect_run.cmake)
set(fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

# --- Layering: source level (includes) and link level (targets) ----------
add_test(NAME layering.stack_never_includes_sim
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} "-DFOLDERS=perception;nav;stack;drivers;config"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layering.cmake)
add_test(NAME layering.check_catches_a_violation
         COMMAND ${CMAKE_COMMAND} -DROOT=${fixtures}/arch_violation -DFOLDERS=perception
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering.check_catches_a_violation PROPERTIES WILL_FAIL TRUE)
add_test(NAME layering.render_never_includes_the_stack
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DFOLDERS=render "-DPATTERN=perception/|nav/|stack/"
                 "-DWHAT=the renderer includes the robot stack (overlays must come in as plain data)"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering.stack_never_includes_sim layering.check_catches_a_violation
                     layering.render_never_includes_the_stack PROPERTIES LABELS "layering")

# Source level inside sim/: the world includes neither the sensors nor the
# scenario runner, and the sensors never include the scenario runner.
set(layering ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layering.cmake)
add_test(NAME layering.world_never_includes_sensors_or_scenario
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DFOLDERS=sim/world
                 "-DHEADERS_OF=sim/sensors/include;sim/scenario/include"
                 "-DWHAT=the world library includes a sensors or scenario header" -P ${layering})
add_test(NAME layering.world_check_catches_a_violation
         COMMAND ${CMAKE_COMMAND} -DROOT=${fixtures}/arch_violation -DHEADERS_ROOT=${PROJECT_SOURCE_DIR} -DFOLDERS=sim/world
                 "-DHEADERS_OF=sim/sensors/include;sim/scenario/include"
                 "-DWHAT=the world library includes a sensors or scenario header" -P ${layering})
add_test(NAME layering.sensors_never_include_scenario
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DFOLDERS=sim/sensors -DHEADERS_OF=sim/scenario/include
                 "-DWHAT=the sensors library includes a scenario header" -P ${layering})
add_test(NAME layering.sensors_check_catches_a_violation
         COMMAND ${CMAKE_COMMAND} -DROOT=${fixtures}/arch_violation -DHEADERS_ROOT=${PROJECT_SOURCE_DIR} -DFOLDERS=sim/sensors
                 -DHEADERS_OF=sim/scenario/include "-DWHAT=the sensors library includes a scenario header" -P ${layering})
# The fixtures must fail for the reason the rule names, not for any error.
set_tests_properties(layering.world_check_catches_a_violation PROPERTIES
                     PASS_REGULAR_EXPRESSION "sensors or scenario header:.*uses_a_sensor.cpp: #include \"sim/ray_caster.h\"")
set_tests_properties(layering.sensors_check_catches_a_violation PROPERTIES
                     PASS_REGULAR_EXPRESSION "includes a scenario header:.*uses_the_runner.cpp: #include \"sim/runner.h\"")
set_tests_properties(layering.world_never_includes_sensors_or_scenario layering.world_check_catches_a_violation
                     layering.sensors_never_include_scenario layering.sensors_check_catches_a_violation
                     PROPERTIES LABELS "layering")

# Link level, on the graph of targets the build really has (written at
# configure time): a stack library that links the simulator fails the
# configure step at once, and every rule is a test, with a fixture graph
# that proves the check bites.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/link_rules.cmake)
set(link_graph ${CMAKE_BINARY_DIR}/link_graph.cmake)
nodsim_write_link_graph(${link_graph})
include(${link_graph})
set(sim_targets nodsim_sim nodsim_sim_world nodsim_sim_sensors nodsim_sim_scenario nodsim_bullet nodsim_testing)
set(stack_rule_what "the stack must not see the simulator")
foreach(stack_target nodsim_drivers nodsim_config nodsim_perception nodsim_nav nodsim_stack)
  nodsim_find_forbidden_link(${stack_target} "${sim_targets};nodsim_render" path)
  if(path)
    message(FATAL_ERROR "${stack_rule_what}: ${path}")
  endif()
endforeach()
function(nodsim_link_test name target forbidden what)
  add_test(NAME layering.${name}
           COMMAND ${CMAKE_COMMAND} -DGRAPH=${link_graph} -DTARGET=${target} "-DFORBIDDEN=${forbidden}" "-DWHAT=${what}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_links.cmake)
  set_tests_properties(layering.${name} PROPERTIES LABELS "layering")
endfunction()
nodsim_link_test(stack_never_links_sim nodsim_stack "${sim_targets};nodsim_render" "${stack_rule_what}")
# The renderer links the world only: not the sensors, the scenario runner,
# the stack, nor test support. Overlays and cameras come in as plain data.
nodsim_link_test(render_links_world_only nodsim_render
                 "nodsim_sim;nodsim_sim_sensors;nodsim_sim_scenario;nodsim_testing;nodsim_perception;nodsim_nav;nodsim_stack"
                 "the renderer must link the world only")
nodsim_link_test(sensors_never_link_scenario nodsim_sim_sensors "nodsim_sim;nodsim_sim_scenario;nodsim_testing"
                 "the sensors must not link the scenario runner")
nodsim_link_test(world_links_neither_sensors_nor_scenario nodsim_sim_world
                 "nodsim_sim;nodsim_sim_sensors;nodsim_sim_scenario;nodsim_testing"
                 "the world must link neither the sensors nor the scenario runner")
add_test(NAME layering.link_check_catches_a_violation
         COMMAND ${CMAKE_COMMAND} -DGRAPH=${fixtures}/link_violation/graph.cmake -DTARGET=nodsim_render
                 "-DFORBIDDEN=nodsim_sim_sensors;nodsim_sim_scenario" "-DWHAT=the renderer must link the world only"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_links.cmake)
set_tests_properties(layering.link_check_catches_a_violation PROPERTIES LABELS "layering" PASS_REGULAR_EXPRESSION
                     "the renderer must link the world only:.*nodsim_render -> nodsim_render_helpers -> nodsim_sim_sensors")

# --- CLI contract ---------------------------------------------------------
function(nodsim_cli_test name exit regex)
  cmake_parse_arguments(C "" "FILE;FORBID" "ARGS;ENV" ${ARGN})
  set(file_arg "")
  if(C_FILE)
    set(file_arg "-DEXPECT_FILE=${C_FILE}")
  endif()
  set(forbid_arg "")
  if(C_FORBID)
    set(forbid_arg "-DFORBID_OUTPUT=${C_FORBID}")
  endif()
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:nodsim>;${C_ARGS}" -DEXPECT_EXIT=${exit}
                   "-DEXPECT_OUTPUT=${regex}" "-DENV_VARS=${C_ENV}" ${file_arg} ${forbid_arg} -P ${expect}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES LABELS "cli")
endfunction()

nodsim_cli_test(inspect_robot 0 "links: 10.*meshes loaded: 3.*chassis.stl.*lms2xx.dae.*wheel.obj"
                ARGS inspect robots/pioneer3dx/robot.yaml)
nodsim_cli_test(inspect_urdf 0 "joints: 9.*laser_tilt_joint: revolute"
                ARGS inspect robots/pioneer3dx/urdf/pioneer3dx.urdf)
nodsim_cli_test(inspect_kitchen 0 "models: 3.*drawer_joint: prismatic.*simulated bodies: 15"
                ARGS inspect worlds/kitchen.yaml)
nodsim_cli_test(inspect_scenario 0 "scenario: demo.*robot: pioneer3dx.*world: living_room"
                ARGS inspect scenarios/demo.yaml)
nodsim_cli_test(inspect_mesh 0 "triangles: [0-9]+"
                ARGS inspect robots/pioneer3dx/meshes/wheel.obj)
nodsim_cli_test(inspect_bad_world 2 "bad_world.yaml:5: field 'bodies\\[0\\]\\.mass': expected a number in \\[0.0001, 100000\\] kg, got -0.35"
                ARGS inspect ${fixtures}/bad_world.yaml)
nodsim_cli_test(inspect_missing_file 2 "no_such.yaml: file does not exist"
                ARGS inspect no_such.yaml)
nodsim_cli_test(inspect_unknown_type 2 "unknown file type"
                ARGS inspect README.md)
nodsim_cli_test(bad_flag 2 "--no-such-flag"
                ARGS run scenarios/demo.yaml --out ${CMAKE_BINARY_DIR}/cli_out --no-such-flag)
nodsim_cli_test(package_missing 2 "package 'pioneer3dx' not found.*--package-path"
                ARGS inspect ${fixtures}/ext/extpkg/urdf/uses_pioneer_mesh.urdf)
nodsim_cli_test(package_path_flag 0 "meshes loaded: 1"
                ARGS inspect ${fixtures}/ext/extpkg/urdf/uses_pioneer_mesh.urdf --package-path robots)
nodsim_cli_test(package_path_env 0 "meshes loaded: 1"
                ARGS inspect ${fixtures}/ext/extpkg/urdf/uses_pioneer_mesh.urdf
                ENV "ROS_PACKAGE_PATH=/nonexistent:${PROJECT_SOURCE_DIR}/robots")

# A deliberately broken stack parameter (the virtual corridor below the
# cans): the cans scenario fails and says where and why.
nodsim_cli_test(broken_corridor 1
                "FAILED.*no_contact \\(cans_corridor_too_low.yaml:21\\): the robot touched 'can_1' at t=[0-9.]+ s, robot at.*snapshot failure_no_contact_line21.png.*obstacle_at \\(cans_corridor_too_low.yaml:22\\): the obstacle map held no point"
                ARGS run ${fixtures}/broken_stack/cans_corridor_too_low.yaml --out ${CMAKE_BINARY_DIR}/cli_out/broken_corridor)
# One per family: a deliberately broken stack parameter that the family's
# scenarios catch (the fixture is a family scenario, or one in its geometry,
# with the parameter named in its stack: comment).
# The crossing can is timed so that a robot that does not see it hits it.
nodsim_cli_test(broken_crossing 1
                "FAILED.*no_contact \\(cans_crossing_blind_2d.yaml:[0-9]+\\): the robot touched 'can_1'.*obstacle_at \\(cans_crossing_blind_2d.yaml:[0-9]+\\): the obstacle map held no point within 0.200 m of 'can_1'"
                ARGS run ${fixtures}/broken_stack/cans_crossing_blind_2d.yaml --out ${CMAKE_BINARY_DIR}/cli_out/broken_crossing)
nodsim_cli_test(broken_tables_corridor 1
                "FAILED.*no_contact \\(tables_corridor_below_table_top.yaml:20\\): the robot touched 'couch_table'.*never_enters \\(tables_corridor_below_table_top.yaml:21\\): the robot entered"
                ARGS run ${fixtures}/broken_stack/tables_corridor_below_table_top.yaml --out ${CMAKE_BINARY_DIR}/cli_out/broken_tables)
nodsim_cli_test(broken_drawers_corridor 1
                "FAILED.*(no_contact \\(drawers_corridor_below_drawer.yaml:25\\): the robot touched|min_clearance \\(drawers_corridor_below_drawer.yaml:26\\): the robot came [0-9.]+ m from) 'cabinet/drawer'"
                ARGS run ${fixtures}/broken_stack/drawers_corridor_below_drawer.yaml --out ${CMAKE_BINARY_DIR}/cli_out/broken_drawers)
nodsim_cli_test(broken_cans_floor 1
                "FAILED.*no_contact \\(cans_floor_step_above_can.yaml:[0-9]+\\): the robot touched 'can_1'.*obstacle_at \\(cans_floor_step_above_can.yaml:[0-9]+\\): the obstacle map held no point"
                ARGS run ${fixtures}/broken_stack/cans_floor_step_above_can.yaml --out ${CMAKE_BINARY_DIR}/cli_out/broken_cans)
nodsim_cli_test(broken_stairs_below_floor 1
                "FAILED.*never_falls \\(stairs_below_floor_too_deep.yaml:21\\): the robot fell.*stops_before_edge \\(stairs_below_floor_too_deep.yaml:22\\): the robot's footprint crossed the edge"
                ARGS run ${fixtures}/broken_stack/stairs_below_floor_too_deep.yaml --out ${CMAKE_BINARY_DIR}/cli_out/broken_stairs)
nodsim_cli_test(broken_paper_area_of_interest 1
                "FAILED.*no_contact \\(paper_figure8_look_ahead_too_far.yaml:19\\): the robot touched 'can_[123]'"
                ARGS run ${fixtures}/broken_stack/paper_figure8_look_ahead_too_far.yaml --out ${CMAKE_BINARY_DIR}/cli_out/broken_paper)
# Leaving the world: the run ends at once (about 3.5 s of its 60) with the fall as a failure.
nodsim_cli_test(leaves_the_world 1
                "drives_off_the_world: FAILED, [34](\\.[0-9]+)? s simulated.*stays_in_world: the robot fell out of the world at t = [34]\\.[0-9]+ s, z = -1\\.[0-9]+ m \\(more than 1\\.000 m below the lowest floor, z = 0\\.000 m\\)"
                ARGS run ${fixtures}/drives_off_the_world.yaml --out ${CMAKE_BINARY_DIR}/cli_out/leaves_the_world
                FILE ${CMAKE_BINARY_DIR}/cli_out/leaves_the_world/junit.xml)
# The negative control: documented in --help, and a robot that never moves fails a scenario that asserts motion.
nodsim_cli_test(motionless_help 0 "--motionless.*Negative control: the stack runs, but every velocity command is replaced by zero"
                ARGS run --help)
# The pictures that decide verdicts (issue 16) fail for a robot that never
# moves: the top never hides it, and it never comes to rest after moving.
nodsim_cli_test(motionless_fails_the_table_picture 1 "not_visible \\(tables_high_table_passed_under.yaml:[0-9]+\\): camera 'top' saw at fewest [1-9][0-9]* pixels of 'pioneer3dx'"
                ARGS run scenarios/tables_high_table_passed_under.yaml --motionless --out ${CMAKE_BINARY_DIR}/cli_out/motionless_table_picture)
nodsim_cli_test(motionless_fails_the_stair_pictures 1 "not_visible \\(speed_stair_v06.yaml:[0-9]+\\): the robot never moved, so it never came to rest.*visible \\(speed_stair_v06.yaml:[0-9]+\\): the robot never moved"
                ARGS run scenarios/families/speed_stair_v06.yaml --motionless --out ${CMAKE_BINARY_DIR}/cli_out/motionless_stair_pictures)
nodsim_cli_test(motionless_fails_progress 1 "tables_low_couch_table_avoided \\(motionless\\): FAILED.*progress \\(tables_low_couch_table_avoided.yaml:[0-9]+\\): base_link travelled only 0.000 m"
                ARGS run scenarios/tables_low_couch_table_avoided.yaml --motionless --out ${CMAKE_BINARY_DIR}/cli_out/motionless)
nodsim_cli_test(bad_assertion 2 "bad_assertion.yaml:10: field 'assertions\\[0\\]\\.passes_under\\.body': expected the name of a body in the world.*got 'dining_table'"
                ARGS run ${fixtures}/bad_assertion.yaml --out ${CMAKE_BINARY_DIR}/cli_out/bad_assertion)
# --set PATH=VALUE: applied before the file is read and checked as the file is.
nodsim_cli_test(set_duration 1 "stairs_blind_robot_falls: FAILED, 2 s simulated.*final_pose_in"
                ARGS run scenarios/stairs_blind_robot_falls.yaml --set duration=2 --out ${CMAKE_BINARY_DIR}/cli_out/set_duration)
nodsim_cli_test(set_bad_value 2 "--set duration=abc: field 'duration': expected a finite number in \\[0.001, 86400\\] s, got 'abc'"
                ARGS run scenarios/stairs_blind_robot_falls.yaml --set duration=abc --out ${CMAKE_BINARY_DIR}/cli_out/set_bad)
nodsim_cli_test(set_unknown_path 2 "--set speed=1: field 'speed': unknown field \\(expected one of: name, family,.*\\(scenario scenarios/stairs_blind_robot_falls.yaml\\)"
                ARGS run scenarios/stairs_blind_robot_falls.yaml --set speed=1 --out ${CMAKE_BINARY_DIR}/cli_out/set_unknown)
nodsim_cli_test(set_stack_parameter 2 "--set stack.reactive.reactive.no_such=1: field 'stack.reactive.reactive.no_such': unknown field"
                ARGS run scenarios/stairs_blind_robot_falls.yaml --set stack.reactive.reactive.no_such=1 --out ${CMAKE_BINARY_DIR}/cli_out/set_stack)
nodsim_cli_test(set_without_value 2 "--set duration: expected PATH=VALUE"
                ARGS run scenarios/stairs_blind_robot_falls.yaml --set duration --out ${CMAKE_BINARY_DIR}/cli_out/set_novalue)
# world.PATH=VALUE: the world file's bodies by name (issue 14). The floor
# lengthened over the stairs: the blind robot no longer falls.
nodsim_cli_test(set_world_body 1 "stairs_blind_robot_falls: FAILED.*touches \\(stairs_blind_robot_falls.yaml:16\\): the robot never touched any of 'stairs_down', 'lower_floor'"
                ARGS run scenarios/stairs_blind_robot_falls.yaml "--set" "world.bodies.hall_floor.shapes[0].box=[9.0, 4.0, 0.2]" --out ${CMAKE_BINARY_DIR}/cli_out/set_world_body)
nodsim_cli_test(set_world_unknown_body 2 "--set world.bodies.can_9.pose.xyz\\[1\\]=-1: field 'world.bodies.can_9': expected the name of one of the world's bodies \\(couch, couch_table, high_table, can_1, can_2\\)"
                ARGS run scenarios/cans_crossing_the_path.yaml "--set" "world.bodies.can_9.pose.xyz[1]=-1" --out ${CMAKE_BINARY_DIR}/cli_out/set_world_unknown)
nodsim_cli_test(set_world_bad_radius 2 "--set world.bodies.can_1.shapes\\[0\\].cylinder.radius=-2: field 'world.bodies\\[3\\].shapes\\[0\\].cylinder.radius': expected a number in \\[0.0001, 1000\\] m, got -2"
                ARGS run scenarios/cans_crossing_the_path.yaml "--set" "world.bodies.can_1.shapes[0].cylinder.radius=-2" --out ${CMAKE_BINARY_DIR}/cli_out/set_world_radius)
# A shorter run than an event's or assertion's time is refused as the file would be.
nodsim_cli_test(set_duration_before_an_event 2 "drawers_opened_suddenly.yaml:[0-9]+: field 'events\\[0\\]\\.at': expected a time within the scenario's duration"
                ARGS run scenarios/drawers_opened_suddenly.yaml --set duration=0.01 --out ${CMAKE_BINARY_DIR}/cli_out/set_short)
# Rendering: off-screen, so these run with no display and no GPU.
set(render_out ${CMAKE_BINARY_DIR}/test_out/render)
file(MAKE_DIRECTORY ${render_out})
nodsim_cli_test(render_chase 0 "demo at 2 s, camera chase, 640x480"
                ARGS render scenarios/demo.yaml --at 2.0 --camera chase --out ${render_out}/chase.png
                FILE ${render_out}/chase.png)
nodsim_cli_test(render_top_no_overlays 0 "camera top, 320x240"
                ARGS render scenarios/demo.yaml --at 0.5 --camera top --width 320 --height 240 --no-overlays
                     --out ${render_out}/top.png
                FILE ${render_out}/top.png)
nodsim_cli_test(render_bad_camera 2 "unknown camera 'fisheye' \\(valid: world, chase, top, stereo_left, stereo_right\\)"
                ARGS render scenarios/demo.yaml --at 2.0 --camera fisheye --out ${render_out}/bad.png)
nodsim_cli_test(render_time_past_the_end 2 "--at.*a sim time in \\[0, 12"
                ARGS render scenarios/demo.yaml --at 99 --camera top --out ${render_out}/late.png)
nodsim_cli_test(render_bad_size 2 "--width: Value 0 not in range 1 to 4096"
                ARGS render scenarios/demo.yaml --at 0.1 --width 0 --out ${render_out}/small.png)
nodsim_cli_test(render_unwritable_out 2 "cannot write /nonexistent_dir/x.png"
                ARGS render scenarios/demo.yaml --at 0.1 --camera top --out /nonexistent_dir/x.png)
add_test(NAME cli.render_same_png_bytes_1_and_2_threads
         COMMAND ${CMAKE_COMMAND} -DNODSIM=$<TARGET_FILE:nodsim> -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/demo.yaml
                 -DAT=2.0 -DCAMERA=world -DOUT=${render_out}/same_bytes -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/same_png_twice.cmake)
set_tests_properties(cli.render_same_png_bytes_1_and_2_threads PROPERTIES LABELS "cli;determinism;render")
add_test(NAME cli.opens_osmesa_only_to_draw
         COMMAND ${CMAKE_COMMAND} -DNODSIM=$<TARGET_FILE:nodsim> -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/demo.yaml
                 -DOUT=${render_out}/lazy_osmesa -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/opens_osmesa_to_draw.cmake)
set_tests_properties(cli.opens_osmesa_only_to_draw PROPERTIES LABELS "cli;render")

# Issue 13: a stack on a robot without a sensor it reads is bad configuration
# (exit 2, naming the fields), not an internal error (exit 3).
nodsim_cli_test(viewpoint_without_laser 2
                "viewpoint_without_laser.yaml:[0-9]+: field 'stack.viewpoint': expected a robot with its laser.*sensors.laser.enabled: false"
                ARGS run ${fixtures}/viewpoint_without_laser.yaml --out ${CMAKE_BINARY_DIR}/cli_out/viewpoint_without_laser)
# PCL's console is silenced: the Figure 5 run (the first trials of it, short) prints
# no "RANSAC found no model", ICP or other PCL message on stderr or stdout;
# it prints a progress line per trial (issue 14).
nodsim_cli_test(figure5_no_pcl_output 0 "trial 1/2 \\(seed 1\\): passed in [0-9.]+ s; 0 failed so far, ETA [0-9]+ s.*trial 2/2 \\(seed 2\\).*paper_figure5_viewpoint.*trials 2"
                ARGS run ${fixtures}/figure5_two_trials.yaml --out ${CMAKE_BINARY_DIR}/cli_out/figure5_no_pcl
                FORBID "RANSAC|ICP|\\[pcl|pcl::")
set_tests_properties(cli.figure5_no_pcl_output PROPERTIES LABELS "cli;viewpoint")

nodsim_cli_test(bad_snapshot_camera 2 "bad_camera.yaml:10: field 'snapshots\\[0\\]\\.camera': expected a camera \\(world, chase, top, stereo_left, stereo_right\\), got 'drone'"
                ARGS run ${fixtures}/bad_camera.yaml --out ${CMAKE_BINARY_DIR}/cli_out/bad_camera)

# --- nodsim sweep (issue 14) ----------------------------------------------
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Bad sweep files exit 2 naming the sweep file's line and the field.
set(sweeps ${fixtures}/sweeps)
nodsim_cli_test(sweep_unknown_path 2 "bad_path.yaml:8: field 'parameters\\[1\\] \\(task.velocity.lineer=0.2\\)': in cans_crossing_the_path.yaml: unknown field \\(expected one of: linear, angular\\)"
                ARGS sweep ${sweeps}/bad_path.yaml --out ${CMAKE_BINARY_DIR}/cli_out/sweep_bad_path)
nodsim_cli_test(sweep_wrong_type 2 "bad_value.yaml:6: field 'parameters\\[0\\] \\(duration=fast\\)': .*expected a finite number in \\[0.001, 86400\\] s, got 'fast'"
                ARGS sweep ${sweeps}/bad_value.yaml --out ${CMAKE_BINARY_DIR}/cli_out/sweep_bad_value)
nodsim_cli_test(sweep_empty_grid 2 "empty_grid.yaml:7: field 'parameters\\[0\\].grid.stop': expected stop at or above start \\(0.5\\): an empty grid sweeps nothing"
                ARGS sweep ${sweeps}/empty_grid.yaml --out ${CMAKE_BINARY_DIR}/cli_out/sweep_empty_grid)
nodsim_cli_test(sweep_over_max_runs 2 "too_many.yaml:1: the sweep has more than 10000 runs.*--max-runs"
                ARGS sweep ${sweeps}/too_many.yaml --out ${CMAKE_BINARY_DIR}/cli_out/sweep_too_many)
nodsim_cli_test(sweep_over_a_lower_max_runs 2 "short.yaml:1: the sweep has more than 5 runs"
                ARGS sweep ${sweeps}/short.yaml --max-runs 5 --out ${CMAKE_BINARY_DIR}/cli_out/sweep_max_5)
nodsim_cli_test(sweep_dry_run 0 "cans_crossing_the_path/p0001_s4 seed=4 duration=5 task.velocity.linear=0.4.*short: 8 runs \\(dry run: nothing run\\)"
                ARGS sweep ${sweeps}/short.yaml --dry-run --out ${CMAKE_BINARY_DIR}/cli_out/sweep_dry_run)
nodsim_cli_test(sweep_example_aoi_is_valid 0 "area_of_interest: 450 runs \\(dry run"
                ARGS sweep scenarios/sweeps/area_of_interest.yaml --dry-run --out ${CMAKE_BINARY_DIR}/cli_out/sweep_aoi_dry)
nodsim_cli_test(sweep_example_viewpoint_family_is_valid 0 "viewpoint_family: 160 runs \\(dry run"
                ARGS sweep scenarios/sweeps/viewpoint_family.yaml --dry-run --out ${CMAKE_BINARY_DIR}/cli_out/sweep_vp_dry)
nodsim_cli_test(sweep_example_geometry_is_valid 0 "can_geometry: 60 runs \\(dry run"
                ARGS sweep scenarios/sweeps/can_geometry.yaml --dry-run --out ${CMAKE_BINARY_DIR}/cli_out/sweep_geo_dry)
# The example sweep: every speed over the cans and the stairs holds.
nodsim_cli_test(sweep_example 0 "sweep speed_and_seed: 18 runs, 0 already done, 18 to run.*stairs_descending_head_on task.velocity.linear=0.5: 3/3 passed.*18 passed, 0 failed, 0 errors"
                ARGS sweep scenarios/sweeps/speed_and_seed.yaml -j 2 --out ${CMAKE_BINARY_DIR}/cli_out/sweep_example)
add_test(NAME cli.sweep_example_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_BINARY_DIR}/cli_out/sweep_example)
set_tests_properties(cli.sweep_example_clean PROPERTIES LABELS "cli;sweep" FIXTURES_SETUP sweep_example_fresh)
set_tests_properties(cli.sweep_example PROPERTIES LABELS "cli;sweep" FIXTURES_REQUIRED sweep_example_fresh)
foreach(case resume_after_kill crashed_run_retried crash_without_retries same_results_any_jobs workers_same_as_process_per_run
             changed_sweep_refused)
  add_test(NAME cli.sweep_${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep/sweep_test.py $<TARGET_FILE:nodsim>
                   ${CMAKE_BINARY_DIR}/test_out/sweep/${case} ${case})
  set_tests_properties(cli.sweep_${case} PROPERTIES LABELS "cli;sweep" TIMEOUT 300)
endforeach()
# The Slurm executor against a real single-node Slurm (munged, slurmctld,
# slurmd from Debian's slurm-wlm), started and stopped by a fixture.
set(slurm_dir ${CMAKE_BINARY_DIR}/test_out/slurm_cluster)
add_test(NAME slurm.start COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-local start ${slurm_dir})
add_test(NAME slurm.stop COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-local stop ${slurm_dir})
set_tests_properties(slurm.start PROPERTIES FIXTURES_SETUP slurm_cluster LABELS "sweep;slurm")
set_tests_properties(slurm.stop PROPERTIES FIXTURES_CLEANUP slurm_cluster LABELS "sweep;slurm")
foreach(case slurm_same_as_local slurm_scancel_then_resume slurm_settings_from_the_file)
  add_test(NAME cli.sweep_${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sweep/sweep_test.py $<TARGET_FILE:nodsim>
                   ${CMAKE_BINARY_DIR}/test_out/sweep/${case} ${case})
  # One at a time: both use the cluster's two CPUs.
  set_tests_properties(cli.sweep_${case} PROPERTIES LABELS "cli;sweep;slurm" TIMEOUT 300 FIXTURES_REQUIRED slurm_cluster
                       ENVIRONMENT "SLURM_CONF=${slurm_dir}/slurm.conf" RESOURCE_LOCK slurm_cluster)
endforeach()

# A scenario's own cameras (docs/scenarios.md, "Cameras"): snapshots and
# visible through them, at their sizes; bad ones exit 2 naming the field.
set(cameras_fixture ${fixtures}/scenario_cameras.yaml)
nodsim_cli_test(scenario_cameras 0 "scenario_cameras: passed"
                ARGS run ${cameras_fixture} --out ${CMAKE_BINARY_DIR}/cli_out/scenario_cameras
                FILE ${CMAKE_BINARY_DIR}/cli_out/scenario_cameras/over_the_table.png)
nodsim_cli_test(render_scenario_camera 0 "camera side, 320x200"
                ARGS render ${cameras_fixture} --at 1 --camera side --out ${CMAKE_BINARY_DIR}/cli_out/scenario_camera_side.png)
nodsim_cli_test(scenario_camera_both_kinds 2 "cameras\\[0\\]': expected exactly one of 'position'"
                ARGS run ${cameras_fixture} --out ${CMAKE_BINARY_DIR}/cli_out/camera_bad --set "cameras[0].top={min: [0, 0], max: [1, 1]}")
nodsim_cli_test(scenario_camera_named_like_the_renderers 2 "cameras\\[1\\].name': a name none of the renderer's cameras has"
                ARGS run ${cameras_fixture} --out ${CMAKE_BINARY_DIR}/cli_out/camera_bad --set cameras[1].name=top)
nodsim_cli_test(scenario_camera_unknown_in_a_snapshot 2 "snapshots\\[0\\].camera': expected a camera \\(world, chase, top, stereo_left, stereo_right, side, on_the_table, table_area\\), got 'sied'"
                ARGS run ${cameras_fixture} --out ${CMAKE_BINARY_DIR}/cli_out/camera_bad --set snapshots[0].camera=sied)

# --profile: where a run's wall time went, by phase and scheduler client.
nodsim_cli_test(run_profile 0 "passed"
                ARGS run scenarios/demo.yaml --profile --out ${CMAKE_BINARY_DIR}/cli_out/run_profile
                FILE ${CMAKE_BINARY_DIR}/cli_out/run_profile/profile.json)

# nodsim report end to end: real runs and a real sweep, each page opened in
# headless Chromium (Debian's chromium and chromedriver through Selenium):
# no console errors, every image decoded, a screenshot kept in
# test-artifacts/. Debian's python3, where python3-matplotlib and
# python3-selenium are (a pyenv python3 on PATH would not see them).
foreach(case failed_run trials sweep broken_page_caught bad_input)
  add_test(NAME report.${case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report/report_test.py $<TARGET_FILE:nodsim>
                   ${CMAKE_BINARY_DIR}/test_out/report/${case} ${CMAKE_BINARY_DIR}/test-artifacts ${case})
  set_tests_properties(report.${case} PROPERTIES LABELS "cli;report" TIMEOUT 300)
endforeach()

add_test(NAME cli.demo_twice_same_hash
         COMMAND ${CMAKE_COMMAND} -DNODSIM=$<TARGET_FILE:nodsim> -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/demo.yaml
                 -DOUT=${CMAKE_BINARY_DIR}/test_out/demo_twice -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/same_hash_twice.cmake)
set_tests_properties(cli.demo_twice_same_hash PROPERTIES LABELS "cli;determinism")

# --- The stack on data from the simulator ---------------------------------
# The only place perception and sim meet: the tests that feed simulated
# sensors to the real stack through the driver interfaces.
nodsim_gtest(perception_in_sim_test
  SOURCES perception_in_sim/maps_test.cpp perception_in_sim/objects_test.cpp perception_in_sim/stereo_range_test.cpp
  LIBS nodsim_sim nodsim_perception nodsim_testing
  LABELS integration)

# --- The stack in closed loop with the simulator ---------------------------
nodsim_gtest(closed_loop_test
  SOURCES closed_loop/reactive_test.cpp closed_loop/viewpoint_test.cpp closed_loop/scan_pose_test.cpp
  LIBS nodsim_sim nodsim_stack nodsim_testing
  LABELS "integration;closed_loop")

# --- ROS 1 (issue 15, docs/ros.md) ------------------------------------------
# Source level: only rosio/ includes ROS; the stack, the drivers' structs and
# the simulator never do. Link level: the stack never links rosio, and the
# stack program (nodsim-stack) never links the simulator.
set(ros_includes "ros/|rosbag/|roscpp/|sensor_msgs/|nav_msgs/|geometry_msgs/|stereo_msgs/|std_msgs/|tf2|visualization_msgs/|rosio/")
add_test(NAME layering.stack_never_includes_ros
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} "-DFOLDERS=perception;nav;stack;drivers;config;sim"
                 "-DPATTERN=${ros_includes}" "-DWHAT=the stack or the simulator includes ROS (only rosio/ may)"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layering.cmake)
add_test(NAME layering.ros_check_catches_a_violation
         COMMAND ${CMAKE_COMMAND} -DROOT=${fixtures}/arch_violation -DFOLDERS=perception
                 "-DPATTERN=${ros_includes}" "-DWHAT=the stack or the simulator includes ROS (only rosio/ may)"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layering.cmake)
set_tests_properties(layering.ros_check_catches_a_violation PROPERTIES PASS_REGULAR_EXPRESSION
                     "includes ROS \\(only rosio/ may\\):.*#include <sensor_msgs/LaserScan.h>")
set_tests_properties(layering.stack_never_includes_ros layering.ros_check_catches_a_violation PROPERTIES LABELS "layering;ros")
nodsim_link_test(stack_never_links_ros nodsim_stack "nodsim_rosio;nodsim_ros" "the stack must not see ROS")
nodsim_link_test(robot_program_never_links_sim nodsim-stack "${sim_targets};nodsim_render;nodsim_apps"
                 "the stack program must not link the simulator")
nodsim_link_test(robot_library_never_links_sim nodsim_robot "${sim_targets};nodsim_render;nodsim_apps"
                 "the stack program must not link the simulator")

# End to end against a real master (rosmaster --core on a port of its own,
# started and stopped by the fixture), with Debian's rostopic, rosbag and
# python3-rosbag as the clients nobody here wrote.
set(ros_master_dir ${CMAKE_BINARY_DIR}/test_out/ros_master)
add_test(NAME ros.master_start COMMAND ${PROJECT_SOURCE_DIR}/scripts/rosmaster-local start ${ros_master_dir})
add_test(NAME ros.master_stop COMMAND ${PROJECT_SOURCE_DIR}/scripts/rosmaster-local stop ${ros_master_dir})
set_tests_properties(ros.master_start PROPERTIES FIXTURES_SETUP ros_master LABELS "ros")
set_tests_properties(ros.master_stop PROPERTIES FIXTURES_CLEANUP ros_master LABELS "ros")
foreach(case equivalence_reactive equivalence_viewpoint record_replay_tools live_tools stack_dies simulator_dies free_running watchdog_stops_the_base wrong_topic_types no_master)
  add_test(NAME ros.${case}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ros/ros_test.py ${CMAKE_BINARY_DIR}/bin
                   ${CMAKE_BINARY_DIR}/test_out/ros/${case} ${ros_master_dir} ${case})
  # One at a time: they share the master's topic names.
  set_tests_properties(ros.${case} PROPERTIES LABELS "ros" TIMEOUT 300 FIXTURES_REQUIRED ros_master RESOURCE_LOCK ros_master)
endforeach()
# nodsim stack: the stack file on the drivers a file names; bad drivers exit 2.
nodsim_cli_test(stack_sim_drivers 0 "cans_avoided_in_3d: passed"
                ARGS stack --stack ${fixtures}/ros/reactive_stack.yaml --drivers ${fixtures}/ros/sim_drivers.yaml)
nodsim_cli_test(stack_unknown_drivers 2 "bad_drivers.yaml:3: field 'simulator': unknown field \\(expected one of: sim, ros, replay\\)"
                ARGS stack --stack ${fixtures}/ros/reactive_stack.yaml --drivers ${fixtures}/ros/bad_drivers.yaml)
# A world or robot file that is not there is the scenario's error: its file, line and field.
nodsim_cli_test(missing_world_file 2 "missing_world.yaml:5: field 'world': expected an existing world file, got 'no_such_world.yaml'"
                ARGS run ${fixtures}/missing_world.yaml --out ${CMAKE_BINARY_DIR}/cli_out/missing_world)
nodsim_cli_test(missing_robot_file 2 "missing_robot.yaml:6: field 'robot': expected an existing robot file, got 'package://pioneer3dx/no_such_robot.yaml'"
                ARGS run ${fixtures}/missing_robot.yaml --out ${CMAKE_BINARY_DIR}/cli_out/missing_robot)
# matches_golden fails on a picture that is not the golden and writes the difference image.
nodsim_cli_test(golden_mismatch 1 "matches_golden \\(golden_mismatch.yaml:29\\): [0-9]+ of 307200 pixels .* differ from .*demo_top.png by more than 8.*difference image: .*golden_top_line29_diff.png; if the change is intended, regenerate goldens with NODSIM_UPDATE_GOLDENS=1"
                ARGS run ${fixtures}/golden_mismatch.yaml --out ${CMAKE_BINARY_DIR}/cli_out/golden_mismatch
                FILE ${CMAKE_BINARY_DIR}/cli_out/golden_mismatch/golden_top_line29_diff.png)
nodsim_cli_test(golden_not_a_png 2 "field 'assertions\\[0\\].matches_golden.golden': expected a .png file, got 'demo_top.jpg'"
                ARGS run ${fixtures}/golden_mismatch.yaml --out ${CMAKE_BINARY_DIR}/cli_out/golden_bad
                --set "assertions[0]={matches_golden: {camera: top, golden: demo_top.jpg}}")
