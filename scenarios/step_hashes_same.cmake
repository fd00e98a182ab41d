# Runs a scenario twice with --step-hashes, with two ray-casting threads and
# with one, and requires the same state hash after every physics step, not
# only at the end: a difference that a later step happens to wash out still
# fails, and the message names the first step that differs.
#   -DNODSIM=path -DSCENARIO=file -DOUT=folder [-DEXTRA=arg;arg]
#   [-DSECOND_EXTRA=arg;arg]: more arguments for the one-thread run only (the
#   negative control gives it another seed, and must fail)
foreach(threads 2 1)
  set(more "")
  if(threads EQUAL 1)
    set(more ${SECOND_EXTRA})
  endif()
  execute_process(COMMAND ${NODSIM} run ${SCENARIO} ${EXTRA} ${more} --step-hashes --threads ${threads} --out ${OUT}/threads_${threads}
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(code GREATER 1)
    message(FATAL_ERROR "the run with ${threads} threads exited ${code}:\n${out}${err}")
  endif()
  file(STRINGS ${OUT}/threads_${threads}/step_hashes.txt hashes_${threads} LIMIT_COUNT 200)
endforeach()
list(LENGTH hashes_2 n2)
if(n2 LESS 100)
  message(FATAL_ERROR "step hashes: only ${n2} steps written")
endif()
file(SHA256 ${OUT}/threads_2/step_hashes.txt sha2)
file(SHA256 ${OUT}/threads_1/step_hashes.txt sha1)
if(NOT sha2 STREQUAL sha1)
  # diff's first hunk header names the first step that differs (line N = step N).
  execute_process(COMMAND diff ${OUT}/threads_2/step_hashes.txt ${OUT}/threads_1/step_hashes.txt OUTPUT_VARIABLE d)
  string(REGEX MATCH "^[0-9]+" first "${d}")
  message(FATAL_ERROR "the state hashes differ from step ${first} on (2 threads against 1): ${d}")
endif()
file(STRINGS ${OUT}/threads_2/step_hashes.txt lines REGEX "^[0-9a-f]+$" LENGTH_MINIMUM 16)
list(LENGTH lines steps)
message(STATUS "${steps} steps, the same state hash after each")
