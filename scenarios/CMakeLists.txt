# Every scenario file is a CTest test: `nodsim run` must exit 0.
file(GLOB scenario_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
foreach(file IN LISTS scenario_files)
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME scenario.${name}
           COMMAND nodsim run ${file} --out ${CMAKE_BINARY_DIR}/scenario_out/${name})
  set_tests_properties(scenario.${name} PROPERTIES LABELS "scenario" TIMEOUT 300)
endforeach()
