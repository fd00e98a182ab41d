# Benchmarks: built with the project, run by hand (not CTest tests).
add_executable(bench_world bench_world.cpp)
target_link_libraries(bench_world PRIVATE nodsim_sim benchmark::benchmark)
target_compile_definitions(bench_world PRIVATE NODSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nodsim_target_settings(bench_world)

add_executable(bench_raycast bench_raycast.cpp)
target_link_libraries(bench_raycast PRIVATE nodsim_sim benchmark::benchmark embree mujoco::mujoco TBB::tbb)
target_compile_definitions(bench_raycast PRIVATE NODSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
nodsim_target_settings(bench_raycast)
