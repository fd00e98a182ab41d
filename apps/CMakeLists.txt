# apps: the nodsim command-line program. The only code that may read the
# wall clock (to report wall time and the real-time factor). nodsim_apps
# holds the commands and their reports (unit-tested in test/); main.cpp
# only parses the command line. The contract is tested end to end in
# tests/ (cli.*).
add_library(nodsim_apps
  src/inspect_command.cpp src/run_command.cpp src/render_command.cpp src/package_roots.cpp
  src/plan_view.cpp src/stack_attachment.cpp src/stack_overlays.cpp src/output_files.cpp src/junit_report.cpp
  src/snapshot_hooks.cpp src/trial_stats.cpp src/run_summary.cpp src/run_files.cpp
  src/sweep_plan.cpp src/sweep_results.cpp src/sweep_command.cpp src/sweep_slurm.cpp src/framing.cpp
  src/report_command.cpp src/scenario_cameras.cpp src/run_profile.cpp
  src/renderer_pool.cpp src/exit_codes.cpp src/stack_command.cpp)
target_include_directories(nodsim_apps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nodsim_apps PUBLIC nodsim_sim nodsim_render nodsim_stack nodsim_rosio nodsim_robot nlohmann_json::nlohmann_json PRIVATE PNG::PNG)
target_compile_definitions(nodsim_apps PRIVATE NODSIM_VERSION="${PROJECT_VERSION}"
                                               NODSIM_REPORT_SCRIPT="${PROJECT_SOURCE_DIR}/report/nodsim_report.py")
nodsim_target_settings(nodsim_apps)

add_executable(nodsim src/main.cpp)
target_link_libraries(nodsim PRIVATE nodsim_apps CLI11::CLI11)
nodsim_target_settings(nodsim)

nodsim_gtest(apps_test
  SOURCES test/trial_stats_test.cpp test/run_summary_test.cpp test/junit_report_test.cpp test/run_files_test.cpp
          test/stack_attachment_test.cpp test/sweep_plan_test.cpp
  LIBS nodsim_apps nodsim_testing
  LABELS unit)
