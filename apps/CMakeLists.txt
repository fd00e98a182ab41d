# apps: the nodsim command-line program. The only code that may read the
# wall clock (to report wall time and the real-time factor). Its contract is
# tested end to end in tests/ (cli.*).
add_executable(nodsim
  src/main.cpp src/inspect_command.cpp src/run_command.cpp src/render_command.cpp src/package_roots.cpp
  src/plan_view.cpp src/stack_attachment.cpp src/stack_overlays.cpp src/output_files.cpp src/junit_report.cpp
  src/snapshot_hooks.cpp)
target_include_directories(nodsim PRIVATE src)
target_link_libraries(nodsim PRIVATE nodsim_sim nodsim_render nodsim_stack CLI11::CLI11 nlohmann_json::nlohmann_json PNG::PNG)
nodsim_target_settings(nodsim)
