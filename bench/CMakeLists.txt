# Benchmarks: built with the project, run by hand (not CTest tests).
add_executable(bench_world bench_world.cpp)
target_link_libraries(bench_world PRIVATE nodsim_sim benchmark::benchmark)
target_compile_definitions(bench_world PRIVATE NODSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nodsim_target_settings(bench_world)

add_executable(bench_raycast bench_raycast.cpp)
target_link_libraries(bench_raycast PRIVATE nodsim_sim nodsim_bullet_reference benchmark::benchmark embree mujoco::mujoco TBB::tbb)
target_compile_definitions(bench_raycast PRIVATE NODSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nodsim_target_settings(bench_raycast)

# Perception stages, one program: the virtual maps and the fused-cloud cycle
# on data the simulator produced.
add_executable(bench_perception perception_main.cpp perception_maps_bench.cpp perception_cloud_bench.cpp)
target_link_libraries(bench_perception PRIVATE nodsim_perception nodsim_sim benchmark::benchmark)
target_compile_definitions(bench_perception PRIVATE NODSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nodsim_target_settings(bench_perception)

# Navigation: one costmap update and one DWA cycle.
add_executable(bench_nav nav_bench.cpp)
target_link_libraries(bench_nav PRIVATE nodsim_nav benchmark::benchmark)
nodsim_target_settings(bench_nav)

# Rendering: a 640 x 480 kitchen snapshot with overlays, on one core.
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE nodsim_render nodsim_sim benchmark::benchmark)
target_compile_definitions(bench_render PRIVATE NODSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nodsim_target_settings(bench_render)
