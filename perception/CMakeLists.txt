# perception: the robot's 3D perception (first paper, sections 3.3-4; second
# paper, section 3). Robot code: it sees the world only through drivers/
# messages and never includes or links sim (tests/ checks both).
add_library(nodsim_perception
  src/laser_projection.cpp
  src/floor_classifier.cpp
  src/virtual_map.cpp
  src/virtual_maps.cpp
  src/scan_visibility.cpp
  src/perception_config.cpp
  src/cloud_fusion.cpp
  src/camera_view.cpp
  src/object_detector.cpp
  src/wall_removal.cpp
  src/speckle_filter.cpp)
target_include_directories(nodsim_perception PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nodsim_perception PUBLIC nodsim_drivers nodsim_config Eigen3::Eigen nodsim_pcl)
# The block matcher's speckle filter, as stereo_image_proc runs it. Found
# directly: OpenCV's CMake config comes only with libopencv-dev, which pulls
# in every module (video, GUI); scripts/setup installs calib3d's alone.
find_path(OPENCV_INCLUDE_DIR opencv2/calib3d.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(OPENCV_CORE_LIBRARY opencv_core REQUIRED)
find_library(OPENCV_CALIB3D_LIBRARY opencv_calib3d REQUIRED)
target_include_directories(nodsim_perception SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR})
target_link_libraries(nodsim_perception PRIVATE ${OPENCV_CALIB3D_LIBRARY} ${OPENCV_CORE_LIBRARY})
nodsim_target_settings(nodsim_perception)
# sqrt never sees a negative argument here (squared distances), so errno is
# never set; without the flag GCC still guards each sqrtsd with a branch to
# the library call, which also keeps SOR's and the maps' loops scalar. The
# results are the same: sqrt is correctly rounded either way.
target_compile_options(nodsim_perception PRIVATE -fno-math-errno)
# PCL's sample-consensus models, now compiled here (cmake/Dependencies.cmake),
# give GCC a false "may be used uninitialized" on a covariance matrix.
set_source_files_properties(src/object_detector.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

nodsim_gtest(perception_test
  SOURCES
    test/laser_projection_test.cpp
    test/floor_classifier_test.cpp
    test/virtual_map_test.cpp
    test/virtual_maps_test.cpp
    test/scan_visibility_test.cpp
    test/cloud_fusion_test.cpp
    test/object_detector_test.cpp
    test/camera_view_test.cpp
    test/object_extent_test.cpp
    test/wall_removal_test.cpp
    test/neighbour_search_test.cpp
  LIBS nodsim_perception
  LABELS unit)
# neighbour_search_test checks the internal header's fast paths against its plain ones.
target_include_directories(perception_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
