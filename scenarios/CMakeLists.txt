# Every scenario file is a CTest test, `scenario.NAME`, labelled `scenario`
# and by the file's `family:` (tables, drawers, cans, stairs, paper, demo),
# so `ctest -L cans` runs one family. `nodsim run` must exit 0: every
# assertion held. A second test per scenario, `scenario_rerun.NAME`, runs it
# again with one ray-casting thread instead of two and requires the same
# state_hash (the whole suite, rerun).
# `behaviour.scenario_hashes_match_baseline` compares every scenario's
# state_hash with tests/baselines/behaviour_hashes.txt: a refactoring leaves
# them all as they are; a change of behaviour updates the list
# (scripts/behaviour_hashes update) and says why in its commit.
file(GLOB scenario_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
foreach(file IN LISTS scenario_files)
  get_filename_component(name ${file} NAME_WE)
  file(STRINGS ${file} family_line REGEX "^family: *[a-z]+")
  if(NOT family_line)
    message(FATAL_ERROR "${file}: every scenario needs a 'family:' line (its CTest label)")
  endif()
  string(REGEX REPLACE "^family: *([a-z]+).*" "\\1" family "${family_line}")
  set(out ${CMAKE_BINARY_DIR}/scenario_out/${name})
  list(APPEND scenario_fixtures scenario_${name})
  add_test(NAME scenario.${name}
           COMMAND nodsim run ${file} --out ${out} --threads 2)
  set_tests_properties(scenario.${name} PROPERTIES LABELS "scenario;${family}" TIMEOUT 300
                       FIXTURES_SETUP scenario_${name})
  add_test(NAME scenario_rerun.${name}
           COMMAND ${CMAKE_COMMAND} -DNODSIM=$<TARGET_FILE:nodsim> -DSCENARIO=${file} -DFIRST=${out}
                   -DOUT=${CMAKE_BINARY_DIR}/scenario_rerun/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/rerun_same_hash.cmake)
  set_tests_properties(scenario_rerun.${name} PROPERTIES LABELS "scenario;determinism;${family}" TIMEOUT 300
                       FIXTURES_REQUIRED scenario_${name})
endforeach()

find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME behaviour.scenario_hashes_match_baseline
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/behaviour_hashes check --runs ${CMAKE_BINARY_DIR}/scenario_out)
set_tests_properties(behaviour.scenario_hashes_match_baseline PROPERTIES LABELS "determinism"
                     FIXTURES_REQUIRED "${scenario_fixtures}")
