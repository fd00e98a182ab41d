cmake_minimum_required(VERSION 3.22)
project(nodsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(NODSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NODSIM_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)

include(cmake/NodsimTargets.cmake)
include(cmake/Dependencies.cmake)

enable_testing()

# Dependency graph (no cycles; perception and nav never see sim):
#   drivers, config  <- sim_world <- sim_sensors <- sim_scenario <- apps
#   sim_world <- render <- apps (render never sees the stack nor the sensors
#                                or scenarios; overlays are plain data)
#   drivers, config  <- perception <- nav <- stack
#   sim + stack <- apps, tests (the only places they meet)
#   testing: shared by tests and benches only
add_subdirectory(drivers)
add_subdirectory(config)
add_subdirectory(sim)
add_subdirectory(testing)
add_subdirectory(render)
add_subdirectory(perception)
add_subdirectory(nav)
add_subdirectory(stack)
add_subdirectory(rosio)
add_subdirectory(robot)
add_subdirectory(apps)
add_subdirectory(scenarios)
add_subdirectory(tests)
if(NODSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
