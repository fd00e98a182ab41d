# config: typed configuration from YAML with validation, and the LoadError
# every loader throws (file, line or field, and what was expected). Shared by
# the simulator and the stack, so it depends on neither.
add_library(nodsim_config src/load_error.cpp src/text_file.cpp src/yaml_node.cpp)
target_include_directories(nodsim_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(nodsim_config PUBLIC Eigen3::Eigen yaml-cpp)
nodsim_target_settings(nodsim_config)

nodsim_gtest(config_test SOURCES test/yaml_node_test.cpp test/scratch_file.cpp LIBS nodsim_config LABELS unit)
