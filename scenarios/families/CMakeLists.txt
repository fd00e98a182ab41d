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
# - viewpoint_table_overhang (0/10): the committed target is a strip of the
#   table's top with the leg under its near corner (0.74 x 0.11 x 0.5 m in
#   the start frame, x [1.82, 2.57], y [-0.29, -0.17]): nearer than the box,
#   seen whole once the robot has turned, standing on the floor through the
#   leg, so it qualifies, and the robot goes behind it. Before the viewpoint
#   stack corrected its odometry by the laser and merged views by outlines,
#   the strip's track grew into the box's (merged as inflated boxes) and its
#   centre came within 0.1 m of the box's: 9/10 by that accident. Telling a
#   piece of a table from an object (the laser's points spread across only
#   the leg) is issue 13's item 2, still open: requiring the laser's points
#   to span half the object (and most detections to do so) picks the box,
#   but its track then takes the strip's detections beside it (1/10)
#   and viewpoint_bin_before_cabinet falls to 5/10.
# (viewpoint_cabinet_2m6 passes, 9/10, since nav/scan_localizer.h: the
# odometry had drifted 0.23 m sideways round the cabinet, and the estimate
# with it.)
set(known_failures viewpoint_table_overhang)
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
