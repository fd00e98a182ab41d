# The scenario families of issue 12, each in its own world
# (worlds/families/): speeds 0.3-1.2 m/s toward tables, drawers, cans and
# stairs, obstacles 0-15 cm beside the path, drops approached at 15-60 deg.
# scripts/make_scenario_families writes them; `family.files_as_generated`
# fails when the committed files differ from its output (edit the generator,
# not the files).
#
# Each file is scenario.NAME (labels scenario, family and its `family:`),
# scenario_rerun.NAME (one ray-casting thread, same state_hash) and
# scenario_long.NAME (three times its duration, label long), as in
# ../CMakeLists.txt. They were written to fail on the stack before issue 12's
# fixes (/work/wt/families_old_verdicts.md holds the verdicts): those in
# `family_known_failures` must FAIL (exit 1) at 1x and at 3x, so the suite
# stays green. The list shrinks as the fixes land; one that starts to pass,
# or fails to run, fails its tests until it is taken off the list.
set(family_known_failures)  # none since issue 12's fixes
set(expect_run ${PROJECT_SOURCE_DIR}/tests/cmake/expect_run.cmake)
file(GLOB family_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
foreach(file IN LISTS family_files)
  get_filename_component(name ${file} NAME_WE)
  file(STRINGS ${file} family_line REGEX "^family: *[a-z]+")
  file(STRINGS ${file} duration_line REGEX "^duration: *[0-9.]+")
  if(NOT family_line OR NOT duration_line)
    message(FATAL_ERROR "${file}: a family scenario needs 'family:' and 'duration:' lines")
  endif()
  string(REGEX REPLACE "^family: *([a-z]+).*" "\\1" family "${family_line}")
  string(REGEX REPLACE "^duration: *([0-9.]+).*" "\\1" duration "${duration_line}")
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "print(repr(3 * float('${duration}')))" OUTPUT_VARIABLE long_duration
                  OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  set(exit 0)
  if(name IN_LIST family_known_failures)
    set(exit 1)
  endif()
  set(out ${CMAKE_BINARY_DIR}/scenario_out/${name})
  add_test(NAME scenario.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:nodsim>;run;${file};--out;${out};--threads;2"
                   -DEXPECT_EXIT=${exit} -P ${expect_run})
  set_tests_properties(scenario.${name} PROPERTIES LABELS "scenario;family;${family}" TIMEOUT 300
                       FIXTURES_SETUP family_${name})
  add_test(NAME scenario_rerun.${name}
           COMMAND ${CMAKE_COMMAND} -DNODSIM=$<TARGET_FILE:nodsim> -DSCENARIO=${file} -DFIRST=${out}
                   -DOUT=${CMAKE_BINARY_DIR}/scenario_rerun/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/../rerun_same_hash.cmake)
  set_tests_properties(scenario_rerun.${name} PROPERTIES LABELS "scenario;determinism;family;${family}" TIMEOUT 300
                       FIXTURES_REQUIRED family_${name})
  add_test(NAME scenario_long.${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:nodsim>;run;${file};--set;duration=${long_duration};--out;${CMAKE_BINARY_DIR}/scenario_long/${name};--threads;2"
                   -DEXPECT_EXIT=${exit} -P ${expect_run})
  set_tests_properties(scenario_long.${name} PROPERTIES LABELS "long;family;${family}" TIMEOUT 300)
  nodsim_motionless_test(${name} ${file} ${family})
endforeach()
foreach(name IN LISTS family_known_failures)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.yaml)
    message(FATAL_ERROR "family_known_failures: no scenario ${name}.yaml in ${CMAKE_CURRENT_SOURCE_DIR}")
  endif()
endforeach()

add_test(NAME family.files_as_generated
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/make_scenario_families --check)
set_tests_properties(family.files_as_generated PROPERTIES LABELS "family;unit")
