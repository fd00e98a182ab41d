# render: off-screen pictures of a World through OSMesa (no display, no GPU):
# colour with overlays, an object-ID pass, metric depth, PNG files and golden
# comparisons. Overlays come in as plain data: render never sees the stack.
add_library(nodsim_render
  src/image.cpp
  src/overlays.cpp
  src/camera.cpp
  src/mesh_cache.cpp
  src/overlay_draw.cpp
  src/renderer.cpp
  src/osmesa_library.cpp
  src/png_io.cpp
  src/golden.cpp)
target_include_directories(nodsim_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nodsim_render
  PUBLIC nodsim_sim_world nodsim_drivers Eigen3::Eigen
  PRIVATE nodsim_osmesa PNG::PNG)
nodsim_target_settings(nodsim_render)

nodsim_gtest(render_test
  SOURCES
    test/camera_test.cpp
    test/id_pass_test.cpp
    test/depth_test.cpp
    test/golden_test.cpp
    test/png_test.cpp
    test/visuals_test.cpp
  LIBS nodsim_render nodsim_sim_sensors nodsim_testing
  LABELS "unit;render")

# Rewrites the stored golden images from the current renderer (review the
# new PNGs before committing them): cmake --build build --target update_goldens
add_custom_target(update_goldens
  COMMAND ${CMAKE_COMMAND} -E env NODSIM_UPDATE_GOLDENS=1 $<TARGET_FILE:render_test> --gtest_filter=Golden*
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DEPENDS render_test
  COMMENT "Regenerating render/test/goldens/*.png")
