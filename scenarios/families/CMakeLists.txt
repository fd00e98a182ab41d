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
# `known_failures` list, which is empty.
#
# The viewpoint family of issue 13 (viewpoint_*.yaml, `family: viewpoint`)
# are trials over ten seeds each (labels trials, family, viewpoint; no
# scenario_long): `ctest -L viewpoint -L '^trials$' -LE determinism` runs
# the trials alone, without their rerun and motionless controls
# (docs/scenario_families.md).
#
# Known failures of issue 13 (each fails, exit 1; the issue's note has the why):
# - viewpoint_two_boxes (7/10): the near box is the target, but its
#   viewpoint lies 0.45 m from the far box, in that box's inflation band; the
#   nearest free pose within 0.25 m is sometimes still refused.
# - viewpoint_box_against_wall (2/10): the target's estimate takes in part
#   of the wall in some seeds, and the look before giving up is short.
# - viewpoint_cabinet_2m6 (4/10): the robot ends 0.3-0.4 m to the side of
#   the viewpoint, about the odometry's systematic drift over the 3.6 m
#   drive (the wheels' scale errors); the estimate is placed by early views.
set(known_failures viewpoint_two_boxes viewpoint_box_against_wall viewpoint_cabinet_2m6)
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
