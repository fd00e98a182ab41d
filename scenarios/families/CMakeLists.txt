# The scenario families of issues 12 and 13, each in its own world
# (worlds/families/): speeds 0.3-1.2 m/s toward tables, drawers, cans and
# stairs, obstacles 0-15 cm beside the path, drops approached at 15-60 deg.
# scripts/make_scenario_families writes them; `family.files_as_generated`
# fails when the committed files differ from its output (edit the generator,
# not the files).
#
# Each file is scenario.NAME (labels scenario, family and its `family:`),
# scenario_rerun.NAME (one ray-casting thread, same state_hash) and
# scenario_long.NAME (three times its duration, label long), as in
# ../CMakeLists.txt, which registers them (nodsim_scenario_tests). They were
# written to fail on the stack before issue 12's fixes, and 19 of the 28 did
# (docs/scenario_families_old_verdicts.md); a failure now goes on that file's
# `known_failures` list below (issue 12's families have none).
#
# The viewpoint family of issue 13 (viewpoint_*.yaml, `family: viewpoint`)
# are trials over ten seeds each (labels trials, family, viewpoint; no
# scenario_long): `ctest -L viewpoint -L '^trials$' -LE determinism` runs
# the trials alone, without their rerun and motionless controls
# (docs/scenario_families.md).
#
# Known failures of issue 13 (each fails, exit 1; the issue's note has the why):
# - viewpoint_cabinet_2m6 (2/10): the robot ends 0.3-0.44 m from the
#   viewpoint, to the side and beyond it. With the wheels' scale errors at 0
#   it ends within 0.3 m but the target estimate is 0.12-0.19 m off (views
#   from the side, merged as boxes, widen it): both the odometry's systematic
#   drift over the drive around it and the estimate. Seed 2: the goal lies
#   0.35 m beyond the formula's (extent x [2.04, 3.04] m for the true
#   [2.31, 2.89]) and the odometry has drifted 0.23 m sideways at the end.
#   tracker: {merge_outlines: true} makes it 8/10 but small_box_3m5 2/10 and
#   table_overhang 0/10 (whose committed target starts as the table's side
#   and reaches the box only through the inflated merge).
# (viewpoint_two_boxes, 9/10, and viewpoint_box_against_wall, 10/10, pass
# since the laser-priority voxels and the wall removal are the default.)
set(known_failures viewpoint_cabinet_2m6)
# One file per kind of viewpoint task keeps its rerun and motionless control.
set(viewpoint_controls viewpoint_bin_1m6 viewpoint_search_box_left viewpoint_bar_040_right)
file(GLOB family_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
foreach(file IN LISTS family_files)
  file(STRINGS ${file} duration_line REGEX "^duration: *[0-9.]+")
  if(NOT duration_line)
    message(FATAL_ERROR "${file}: a family scenario needs a 'duration:' line")
  endif()
  nodsim_scenario_tests(${file} family)
endforeach()

add_test(NAME family.files_as_generated
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/make_scenario_families --check)
set_tests_properties(family.files_as_generated PROPERTIES LABELS "family;unit")
