cmake_policy(VERSION 3.22)
# CTest: a target never links any of the forbidden ones, directly or through
# others. -DGRAPH=file written by nodsim_write_link_graph (or a fixture)
# -DTARGET=name "-DFORBIDDEN=a;b" -DWHAT="what a violation means"
include(${CMAKE_CURRENT_LIST_DIR}/link_rules.cmake)
include(${GRAPH})
if(NOT DEFINED NODSIM_LINKS_${TARGET})
  message(FATAL_ERROR "${GRAPH} has no target ${TARGET}: the rule would check nothing")
endif()
nodsim_find_forbidden_link(${TARGET} "${FORBIDDEN}" path)
if(path)
  message(FATAL_ERROR "${WHAT}:\n  ${path}")
endif()
message(STATUS "${TARGET} links none of ${FORBIDDEN}")
