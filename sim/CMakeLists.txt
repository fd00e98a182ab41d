# sim: the simulator, as three libraries a reader can tell apart by what they
# may touch (checked by the layering.* tests in tests/):
#   nodsim_sim_world     models, loaders, the Bullet World, the Scheduler, state
#                        hashing, tessellation (Bullet, urdfdom, assimp)
#   nodsim_sim_sensors   the Embree RayCaster, random streams, the LMS and its
#                        servo, stereo, odometry, SimSensors (Embree, TBB)
#   nodsim_sim_scenario  the scenario loader, assertions and their monitor, the
#                        runner, StackProbe
# world <- sensors <- scenario; nodsim_sim is the umbrella of all three.
add_subdirectory(world)
add_subdirectory(sensors)
add_subdirectory(scenario)

add_library(nodsim_sim INTERFACE)
target_link_libraries(nodsim_sim INTERFACE nodsim_sim_world nodsim_sim_sensors nodsim_sim_scenario)
