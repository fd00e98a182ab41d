# Every scenario file is a CTest test, `scenario.NAME`, labelled `scenario`
# (or `trials` for multi-seed files) and by the file's `family:` (tables, drawers, cans, stairs, paper, demo, viewpoint),
# so `ctest -L cans` runs one family. `nodsim run` must exit 0: every
# assertion held. A second test per scenario, `scenario_rerun.NAME`, runs it
# again with one ray-casting thread instead of two and requires the same
# state_hash (the whole suite, rerun).
# `behaviour.scenario_hashes_match_baseline` compares every scenario's
# state_hash with tests/baselines/behaviour_hashes.txt: a refactoring leaves
# them all as they are; a change of behaviour updates the list
# (scripts/behaviour_hashes update) and says why in its commit.
#
# `scenario_long.NAME` runs every single-run scenario (no `trials:`) at three
# times its duration (`--set duration=...`): a verdict must not depend on the
# run stopping just in time. The scenarios in `long_known_failures` fail
# today at 3x (issue 12); their long run must exit
# 1, so the list has to shrink as they are fixed, and one that starts to
# pass, or fails to run, fails the test.
#
# `motionless.NAME` (label `negative`) runs every scenario with
# `nodsim run --motionless`: the stack runs, but every velocity command is
# replaced by zero before the base gets it. A scenario that such a robot
# passes asserts nothing about the robot doing its task, so each must fail
# (exit 1), except those in `motionless_baseline`, each with its reason,
# whose run must pass (exit 0): one that starts to fail motionless fails its
# test until it is taken off the list.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# None today: every scenario, the families' too, fails a robot that never moves.
set(motionless_baseline)
set(long_known_failures)  # none since issue 12: every single-run scenario passes at 3x
# motionless.NAME for one scenario file (other scenario lists call it too).
function(nodsim_motionless_test name file family)
  set(expect_exit 1)
  if(name IN_LIST motionless_baseline)
    set(expect_exit 0)
  endif()
  add_test(NAME motionless.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:nodsim>;run;${file};--motionless;--out;${CMAKE_BINARY_DIR}/motionless/${name};--threads;2"
                   -DEXPECT_EXIT=${expect_exit} -P ${PROJECT_SOURCE_DIR}/tests/cmake/expect_run.cmake)
  set_tests_properties(motionless.${name} PROPERTIES LABELS "negative;${family}" TIMEOUT 300)
endfunction()
# The tests of one scenario file: scenario.NAME, scenario_rerun.NAME,
# motionless.NAME and, for a single run, scenario_long.NAME. `labels` are
# added to each (the families add `family`). A name in `known_failures` must
# fail (exit 1) at 1x and 3x; one in `long_known_failures` at 3x only.
function(nodsim_scenario_tests file labels)
  get_filename_component(name ${file} NAME_WE)
  file(STRINGS ${file} family_line REGEX "^family: *[a-z]+")
  if(NOT family_line)
    message(FATAL_ERROR "${file}: every scenario needs a 'family:' line (its CTest label)")
  endif()
  string(REGEX REPLACE "^family: *([a-z]+).*" "\\1" family "${family_line}")
  set(out ${CMAKE_BINARY_DIR}/scenario_out/${name})
  file(STRINGS ${file} trials_line REGEX "^trials:")
  # Multi-seed trials (Table 3) carry their own label and go first: each
  # takes ten times a single run, and a clean clone has no CTest cost data to
  # schedule them by.
  if(trials_line)
    set(kind trials)
    set(cost 100)
  else()
    set(kind scenario)
    set(cost 1)
  endif()
  set(exit 0)
  if(name IN_LIST known_failures)
    set(exit 1)
  endif()
  set(expect_run ${PROJECT_SOURCE_DIR}/tests/cmake/expect_run.cmake)
  set(tags ${labels} ${family})  # unquoted: an empty `labels` adds nothing
  add_test(NAME scenario.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:nodsim>;run;${file};--out;${out};--threads;2"
                   -DEXPECT_EXIT=${exit} -P ${expect_run})
  set_tests_properties(scenario.${name} PROPERTIES LABELS "${kind};${tags}" TIMEOUT 300 COST ${cost}
                       FIXTURES_SETUP scenario_${name})
  # The viewpoint family's trials are ten runs each: their reruns and
  # motionless controls run for the files in `viewpoint_controls` only (one
  # per kind of task), so that CI stays within its budget.
  set(controls ON)
  if(trials_line AND family STREQUAL "viewpoint" AND NOT name IN_LIST viewpoint_controls)
    set(controls OFF)
  endif()
  if(NOT controls)
    return()
  endif()
  add_test(NAME scenario_rerun.${name}
           COMMAND ${CMAKE_COMMAND} -DNODSIM=$<TARGET_FILE:nodsim> -DSCENARIO=${file} -DFIRST=${out}
                   -DOUT=${CMAKE_BINARY_DIR}/scenario_rerun/${name} -P ${PROJECT_SOURCE_DIR}/scenarios/rerun_same_hash.cmake)
  set_tests_properties(scenario_rerun.${name} PROPERTIES LABELS "${kind};determinism;${tags}" TIMEOUT 300
                       COST ${cost} FIXTURES_REQUIRED scenario_${name})
  nodsim_motionless_test(${name} ${file} ${family})
  file(STRINGS ${file} duration_line REGEX "^duration: *[0-9.]+")
  if(NOT trials_line AND duration_line)
    string(REGEX REPLACE "^duration: *([0-9.]+).*" "\\1" duration "${duration_line}")
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "print(repr(3 * float('${duration}')))" OUTPUT_VARIABLE long_duration
                    OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
    if(name IN_LIST long_known_failures)
      set(exit 1)
    endif()
    add_test(NAME scenario_long.${name}
             COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:nodsim>;run;${file};--set;duration=${long_duration};--out;${CMAKE_BINARY_DIR}/scenario_long/${name};--threads;2"
                     -DEXPECT_EXIT=${exit} -P ${expect_run})
    set_tests_properties(scenario_long.${name} PROPERTIES LABELS "long;${tags}" TIMEOUT 300)
  endif()
endfunction()

# Per-step state hashes, two ray-casting threads against one, with the stack
# in the loop: one scenario per family (issue 16). The whole suite's reruns
# compare the final hash only. In a scenario without the stereo pair the
# thread count changes no code path (the laser casts each beam at its own
# time, one ray at a time: 13 rays per 1 ms step are too few to share), so
# there the rerun checks that a second process gives the same run (nothing
# depends on addresses or uninitialized memory); with the stereo pair (the
# viewpoint family, the demo's stereo_left picture) the camera's rays are
# cast on both threads.
function(nodsim_step_hash_test file)
  get_filename_component(name ${file} NAME_WE)
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${file} family_line REGEX "^family: *[a-z]+")
  string(REGEX REPLACE "^family: *([a-z]+).*" "\\1" family "${family_line}")
  add_test(NAME determinism.step_hashes.${name}
           COMMAND ${CMAKE_COMMAND} -DNODSIM=$<TARGET_FILE:nodsim> -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/${file} "-DEXTRA=${ARGN}"
                   -DOUT=${CMAKE_BINARY_DIR}/step_hashes/${name} -P ${PROJECT_SOURCE_DIR}/scenarios/step_hashes_same.cmake)
  set_tests_properties(determinism.step_hashes.${name} PROPERTIES LABELS "determinism;${family}" TIMEOUT 300)
endfunction()
nodsim_step_hash_test(tables_low_couch_table_avoided.yaml)
nodsim_step_hash_test(drawers_opened_suddenly.yaml)
nodsim_step_hash_test(cans_pushed_in_2d.yaml)
nodsim_step_hash_test(stairs_descending_head_on.yaml)
nodsim_step_hash_test(paper_figure8_3d.yaml)
nodsim_step_hash_test(demo.yaml)
nodsim_step_hash_test(families/viewpoint_small_box_1m2.yaml --seed 1)
# The check bites: another seed for the second run differs at some step.
add_test(NAME determinism.step_hashes_check_catches_a_difference
         COMMAND ${CMAKE_COMMAND} -DNODSIM=$<TARGET_FILE:nodsim> -DSCENARIO=${CMAKE_CURRENT_SOURCE_DIR}/cans_pushed_in_2d.yaml
                 "-DSECOND_EXTRA=--seed;2" -DOUT=${CMAKE_BINARY_DIR}/step_hashes/negative -P ${PROJECT_SOURCE_DIR}/scenarios/step_hashes_same.cmake)
set_tests_properties(determinism.step_hashes_check_catches_a_difference PROPERTIES LABELS "determinism;negative" TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "the state hashes differ from step [0-9]+ on")

set(known_failures)  # none since issue 12's fixes
file(GLOB scenario_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
foreach(file IN LISTS scenario_files)
  get_filename_component(name ${file} NAME_WE)
  list(APPEND scenario_fixtures scenario_${name})
  nodsim_scenario_tests(${file} "")
endforeach()

# A baseline name that is no scenario file (renamed, removed) is refused: the list holds no stale reasons.
file(GLOB_RECURSE all_scenario_files ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
foreach(list_name motionless_baseline known_failures long_known_failures)
  foreach(name IN LISTS ${list_name})
    set(found ${all_scenario_files})
    list(FILTER found INCLUDE REGEX "/${name}\\.yaml$")
    if(NOT found)
      message(FATAL_ERROR "${list_name} names '${name}', which is no scenario file under ${CMAKE_CURRENT_SOURCE_DIR}")
    endif()
  endforeach()
endforeach()

add_test(NAME behaviour.scenario_hashes_match_baseline
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/behaviour_hashes check --runs ${CMAKE_BINARY_DIR}/scenario_out)
set_tests_properties(behaviour.scenario_hashes_match_baseline PROPERTIES LABELS "determinism"
                     FIXTURES_REQUIRED "${scenario_fixtures}")

# The scenario families of issue 12 in their own geometry (families/CMakeLists.txt).
add_subdirectory(families)
