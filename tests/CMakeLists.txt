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

# Link level, at configure time: a stack library that links sim fails the build.
function(nodsim_forbid_link target forbidden)
  if(NOT TARGET ${target})
    return()
  endif()
  set(seen "")
  set(queue ${target})
  while(queue)
    list(POP_FRONT queue current)
    if(current IN_LIST seen OR NOT TARGET ${current})
      continue()
    endif()
    list(APPEND seen ${current})
    get_target_property(type ${current} TYPE)
    set(props INTERFACE_LINK_LIBRARIES)
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      list(APPEND props LINK_LIBRARIES)
    endif()
    foreach(prop IN LISTS props)
      get_target_property(deps ${current} ${prop})
      if(deps)
        foreach(dep IN LISTS deps)
          if(dep STREQUAL forbidden)
            message(FATAL_ERROR "${target} links ${forbidden} (through ${current}): the stack must not see the simulator")
          endif()
          list(APPEND queue ${dep})
        endforeach()
      endif()
    endforeach()
  endwhile()
endfunction()
foreach(stack_target nodsim_drivers nodsim_config nodsim_perception nodsim_nav nodsim_stack)
  nodsim_forbid_link(${stack_target} nodsim_sim)
  nodsim_forbid_link(${stack_target} nodsim_bullet)
  nodsim_forbid_link(${stack_target} nodsim_render)
endforeach()
# The renderer takes overlays as plain data and never links the stack.
foreach(stack_target nodsim_perception nodsim_nav nodsim_stack)
  nodsim_forbid_link(nodsim_render ${stack_target})
endforeach()

# --- CLI contract ---------------------------------------------------------
function(nodsim_cli_test name exit regex)
  cmake_parse_arguments(C "" "FILE" "ARGS;ENV" ${ARGN})
  set(file_arg "")
  if(C_FILE)
    set(file_arg "-DEXPECT_FILE=${C_FILE}")
  endif()
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:nodsim>;${C_ARGS}" -DEXPECT_EXIT=${exit}
                   "-DEXPECT_OUTPUT=${regex}" "-DENV_VARS=${C_ENV}" ${file_arg} -P ${expect}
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
                "FAILED.*no_contact \\(cans_corridor_too_low.yaml:20\\): the robot touched 'can_1' at t=[0-9.]+ s, robot at.*snapshot failure_no_contact_line20.png.*obstacle_at \\(cans_corridor_too_low.yaml:21\\): the obstacle map held no point"
                ARGS run ${fixtures}/broken_stack/cans_corridor_too_low.yaml --out ${CMAKE_BINARY_DIR}/cli_out/broken_corridor)
nodsim_cli_test(bad_assertion 2 "bad_assertion.yaml:10: field 'assertions\\[0\\]\\.passes_under\\.body': expected the name of a body in the world.*got 'dining_table'"
                ARGS run ${fixtures}/bad_assertion.yaml --out ${CMAKE_BINARY_DIR}/cli_out/bad_assertion)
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

nodsim_cli_test(bad_snapshot_camera 2 "bad_camera.yaml:10: field 'snapshots\\[0\\]\\.camera': expected a camera \\(world, chase, top, stereo_left, stereo_right\\), got 'drone'"
                ARGS run ${fixtures}/bad_camera.yaml --out ${CMAKE_BINARY_DIR}/cli_out/bad_camera)

add_test(NAME cli.demo_twice_same_hash
         COMMAND ${CMAKE_COMMAND} -DNODSIM=$<TARGET_FILE:nodsim> -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/demo.yaml
                 -DOUT=${CMAKE_BINARY_DIR}/test_out/demo_twice -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/same_hash_twice.cmake)
set_tests_properties(cli.demo_twice_same_hash PROPERTIES LABELS "cli;determinism")

# --- The stack on data from the simulator ---------------------------------
# The only place perception and sim meet: the tests that feed simulated
# sensors to the real stack through the driver interfaces.
nodsim_gtest(perception_in_sim_test
  SOURCES perception_in_sim/maps_test.cpp perception_in_sim/objects_test.cpp ${PROJECT_SOURCE_DIR}/sim/test/test_paths.cpp
  LIBS nodsim_sim nodsim_perception
  LABELS integration)
target_include_directories(perception_in_sim_test PRIVATE ${PROJECT_SOURCE_DIR}/sim/test)

# --- The stack in closed loop with the simulator ---------------------------
nodsim_gtest(closed_loop_test
  SOURCES closed_loop/reactive_test.cpp closed_loop/viewpoint_test.cpp ${PROJECT_SOURCE_DIR}/sim/test/test_paths.cpp
  LIBS nodsim_sim nodsim_stack
  LABELS "integration;closed_loop")
target_include_directories(closed_loop_test PRIVATE ${PROJECT_SOURCE_DIR}/sim/test)
