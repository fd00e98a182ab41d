# Reruns a scenario with one ray-casting thread and requires the state_hash
# of the first run (FIRST/summary.json, two threads).
#   -DNODSIM=path -DSCENARIO=file -DFIRST=folder -DOUT=folder
file(READ ${FIRST}/summary.json first)
string(JSON hash_first GET "${first}" state_hash)
execute_process(COMMAND ${NODSIM} run ${SCENARIO} --out ${OUT} --threads 1
                RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(code GREATER 1)
  message(FATAL_ERROR "rerun exited ${code}:\n${out}${err}")
endif()
file(READ ${OUT}/summary.json second)
string(JSON hash_second GET "${second}" state_hash)
if(NOT hash_first STREQUAL hash_second)
  message(FATAL_ERROR "state_hash differs on rerun: ${hash_first} (2 threads) vs ${hash_second} (1 thread)")
endif()
message(STATUS "same state_hash ${hash_first}")
