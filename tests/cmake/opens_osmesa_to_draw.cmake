# nodsim opens libOSMesa (and llvmpipe's LLVM) only when it draws
# (render/src/osmesa_library.h): `--help` does not load it, `render` does.
# The loader's own trace (LD_DEBUG=libs) says which libraries a process
# initialised, whatever pulled them in.
# -DNODSIM=path -DSCENARIO=scenario.yaml -DOUT=folder
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=libs ${NODSIM} --help
                RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE trace)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "nodsim --help exited ${code}")
endif()
if(trace MATCHES "calling init: [^\n]*(libOSMesa|libLLVM)")
  string(REGEX MATCH "calling init: [^\n]*(libOSMesa|libLLVM)[^\n]*" line "${trace}")
  message(FATAL_ERROR "nodsim --help initialised a renderer library: ${line}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=libs ${NODSIM} render ${SCENARIO} --at 0.1 --camera top --out ${OUT}/top.png
                RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE trace)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "nodsim render exited ${code}")
endif()
if(NOT trace MATCHES "calling init: [^\n]*libOSMesa")
  message(FATAL_ERROR "nodsim render drew a picture without initialising libOSMesa: the check above would pass vacuously")
endif()
message(STATUS "libOSMesa: not loaded by --help, loaded by render")
