# Every package here is installed by scripts/setup (Debian names in brackets).
find_package(Bullet REQUIRED)                      # libbullet-dev
find_package(Eigen3 3.3 REQUIRED NO_MODULE)        # libeigen3-dev
find_package(assimp REQUIRED)                      # libassimp-dev
find_package(urdfdom REQUIRED)                     # liburdfdom-dev
find_package(yaml-cpp REQUIRED)                    # libyaml-cpp-dev
find_package(nlohmann_json 3 REQUIRED)             # nlohmann-json3-dev
find_package(CLI11 REQUIRED)                       # libcli11-dev
find_package(GTest REQUIRED)                       # libgtest-dev, libgmock-dev
find_package(PNG REQUIRED)                         # libpng-dev
find_package(embree 3 REQUIRED)                    # libembree-dev
find_package(TBB REQUIRED)                         # libtbb-dev
if(NODSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)                 # libbenchmark-dev
  find_package(mujoco REQUIRED)                    # libmujoco-dev
endif()
include(GoogleTest)

# Bullet's config exports variables, not targets: wrap them once.
add_library(nodsim_bullet INTERFACE)
target_include_directories(nodsim_bullet SYSTEM INTERFACE /usr/include/bullet ${BULLET_INCLUDE_DIRS})
target_link_libraries(nodsim_bullet INTERFACE BulletDynamics BulletCollision LinearMath)
target_compile_definitions(nodsim_bullet INTERFACE ${BULLET_DEFINITIONS})

add_library(nodsim_urdfdom INTERFACE)
target_include_directories(nodsim_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(nodsim_urdfdom INTERFACE ${urdfdom_LIBRARIES} tinyxml)
