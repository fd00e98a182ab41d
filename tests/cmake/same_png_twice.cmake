# Renders one scenario state three times in separate processes: twice with
# LP_NUM_THREADS=1 and once with LP_NUM_THREADS=2 (llvmpipe's rasterizer
# threads), and requires the same PNG bytes every time.
#   -DNODSIM=path -DSCENARIO=file -DAT=seconds -DCAMERA=name -DOUT=folder
file(MAKE_DIRECTORY ${OUT})
foreach(run a:1 b:1 c:2)
  string(REPLACE ":" ";" parts ${run})
  list(GET parts 0 name)
  list(GET parts 1 threads)
  file(REMOVE ${OUT}/${name}.png)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env LP_NUM_THREADS=${threads}
                          ${NODSIM} render ${SCENARIO} --at ${AT} --camera ${CAMERA} --out ${OUT}/${name}.png
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "render ${name} (LP_NUM_THREADS=${threads}) exited ${code}:\n${out}${err}")
  endif()
  if(NOT EXISTS ${OUT}/${name}.png)
    message(FATAL_ERROR "render ${name} wrote no ${OUT}/${name}.png")
  endif()
  file(SHA256 ${OUT}/${name}.png hash_${name})
endforeach()
if(NOT hash_a STREQUAL hash_b)
  message(FATAL_ERROR "the same render differs between two runs: ${hash_a} vs ${hash_b}")
endif()
if(NOT hash_a STREQUAL hash_c)
  message(FATAL_ERROR "the render differs between LP_NUM_THREADS=1 and 2: ${hash_a} vs ${hash_c}")
endif()
message(STATUS "same PNG bytes (sha256 ${hash_a})")
