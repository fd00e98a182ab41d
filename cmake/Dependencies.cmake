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
# OSMesa (Mesa's off-screen software rasterizer) for render/: no display and
# no GPU needed, so CI renders like a desktop. Only libOSMesa is linked: it
# carries its own GL entry points, and mixing in libGL would split dispatch.
find_package(PkgConfig REQUIRED)                   # pkg-config
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # libosmesa6-dev
# Headers only: render/src/osmesa_library.cpp opens the library on the
# first picture (dlopen), by the soname its development link points to.
add_library(nodsim_osmesa INTERFACE)
target_include_directories(nodsim_osmesa INTERFACE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(nodsim_osmesa INTERFACE ${CMAKE_DL_LIBS})
file(READ_SYMLINK "${pkgcfg_lib_OSMESA_OSMesa}" NODSIM_OSMESA_SONAME)
get_filename_component(NODSIM_OSMESA_SONAME "${NODSIM_OSMESA_SONAME}" NAME)
if(NOT NODSIM_OSMESA_SONAME MATCHES "^libOSMesa\\.so\\.[0-9]+$")
  message(FATAL_ERROR "OSMesa: ${pkgcfg_lib_OSMESA_OSMesa} should link to libOSMesa.so.N, found '${NODSIM_OSMESA_SONAME}'")
endif()
target_compile_definitions(nodsim_osmesa INTERFACE NODSIM_OSMESA_SONAME="${NODSIM_OSMESA_SONAME}")
# PCL (libpcl-dev): Debian's PCLConfig.cmake drags in VTK, whose exported
# targets need MPI and Qt even for PCL's non-visual modules and then fail to
# configure. The modules used here are found directly instead.
find_path(PCL_INCLUDE_DIR pcl/point_types.h PATH_SUFFIXES pcl-1.13 pcl-1.12 REQUIRED)
# Only pcl_common is linked: PCL_NO_PRECOMPILE makes every PCL header bring
# its template implementations, so the filters, sample consensus, kd-tree,
# registration and segmentation used here are compiled with nodsim instead
# of taken from PCL's libraries. Those libraries instantiate every template
# for every point type, and their ~120,000 symbol bindings (libpcl_features
# alone 57,000, pulled in by libpcl_segmentation) were most of the start-up
# of every nodsim process: `nodsim --help` 0.11 -> 0.04 s, a cost paid by
# each run of a sweep's first start and by each of the suite's ~800 test
# processes. Same source, same results: the behaviour hashes and the
# viewpoint family's 160 state hashes are unchanged.
find_library(PCL_common_LIBRARY pcl_common REQUIRED)
find_package(Boost REQUIRED)
set(PCL_INCLUDE_DIRS ${PCL_INCLUDE_DIR} ${Boost_INCLUDE_DIRS})
# FLANN's headers (PCL's kd-tree, built from headers) compress with LZ4.
find_library(LZ4_LIBRARY lz4 REQUIRED)
set(PCL_LIBRARIES ${PCL_common_LIBRARY} ${LZ4_LIBRARY})
set(PCL_DEFINITIONS PCL_NO_PRECOMPILE)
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

# PCL as a SYSTEM include, so its headers never trip -Werror.
add_library(nodsim_pcl INTERFACE)
target_include_directories(nodsim_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_link_libraries(nodsim_pcl INTERFACE ${PCL_LIBRARIES})
target_compile_definitions(nodsim_pcl INTERFACE ${PCL_DEFINITIONS})

add_library(nodsim_urdfdom INTERFACE)
target_include_directories(nodsim_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(nodsim_urdfdom INTERFACE ${urdfdom_LIBRARIES} tinyxml)

# ROS 1 from Debian (ros-core-dev and the message packages; rosio/ only):
# roscpp's pkg-config file, the message headers under /usr/include, and the
# rosbag storage library, whose headers include pluginlib from Debian's ROS 2
# packaging (pluginlib-dev, librcpputils-dev, libament-index-cpp-dev): its
# pkg-config file names pluginlib.pc, which Debian does not ship, so the
# folders and libraries are named here.
pkg_check_modules(ROSCPP REQUIRED IMPORTED_TARGET roscpp)  # ros-core-dev
find_library(ROSBAG_STORAGE_LIBRARY rosbag_storage REQUIRED)  # librosbag-storage-dev
foreach(lib class_loader ament_index_cpp roslz4 console_bridge)
  find_library(ROS_${lib}_LIBRARY ${lib} REQUIRED)
endforeach()
add_library(nodsim_ros INTERFACE)
target_include_directories(nodsim_ros SYSTEM INTERFACE /usr/include/pluginlib /usr/include/class_loader /usr/include/rcpputils
                                                       /usr/include/rcutils /usr/include/ament_index_cpp)
target_link_libraries(nodsim_ros INTERFACE PkgConfig::ROSCPP ${ROSBAG_STORAGE_LIBRARY} ${ROS_class_loader_LIBRARY}
                                           ${ROS_ament_index_cpp_LIBRARY} ${ROS_roslz4_LIBRARY} ${ROS_console_bridge_LIBRARY})
