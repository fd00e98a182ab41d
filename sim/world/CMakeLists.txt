# nodsim_sim_world: the immutable models and their loaders (URDF via
# urdfdom, meshes via assimp, world and robot YAML), the mutable Bullet
# World, the lockstep Scheduler, state hashing and tessellation.
add_library(nodsim_sim_world
  src/package_resolver.cpp
  src/triangle_mesh.cpp
  src/geometry.cpp
  src/mass_properties.cpp
  src/urdf_loader.cpp
  src/world_loader.cpp
  src/robot_loader.cpp
  src/world.cpp
  src/world_bodies.cpp
  src/world_build.cpp
  src/world_drive.cpp
  src/world_dormant.cpp
  src/world_queries.cpp
  src/world_visuals.cpp
  src/scheduler.cpp
  src/tessellation.cpp)
target_include_directories(nodsim_sim_world PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nodsim_sim_world
  PUBLIC nodsim_drivers nodsim_config Eigen3::Eigen yaml-cpp
  PRIVATE nodsim_bullet nodsim_urdfdom assimp::assimp)
nodsim_target_settings(nodsim_sim_world)
nodsim_unity(nodsim_sim_world world src/world.cpp src/world_build.cpp src/world_bodies.cpp src/world_drive.cpp
             src/world_dormant.cpp src/world_queries.cpp src/world_visuals.cpp)

# nodsim_bullet_reference: plain Bullet ray tests over the world's triangles,
# the reference the RayCaster is checked and benchmarked against. Tests and
# benches only, so the simulator itself does not carry it.
add_library(nodsim_bullet_reference bullet_reference/src/bullet_triangle_reference.cpp)
target_include_directories(nodsim_bullet_reference
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/bullet_reference/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)  # bullet_conversions.h
target_link_libraries(nodsim_bullet_reference PUBLIC nodsim_sim_world Eigen3::Eigen PRIVATE nodsim_bullet)
nodsim_target_settings(nodsim_bullet_reference)

nodsim_gtest(sim_world_test
  SOURCES
    test/package_resolver_test.cpp
    test/urdf_loader_test.cpp
    test/world_loader_test.cpp
    test/scheduler_test.cpp
    test/world_test.cpp
    test/resting_bodies_test.cpp
    test/tessellation_test.cpp
  LIBS nodsim_sim_world nodsim_testing
  LABELS unit)
