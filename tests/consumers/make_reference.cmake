# What eos-query says, for the consumers to match:
#   reference.csv       eos-query's batch output on STATES with the clamp policy
#   expected_error.txt  eos-query's message for the malformed file, without its "eos-query: error: "
# cmake -DQUERY=<eos-query> -DEOS=<file> -DSTATES=<csv> -DMALFORMED=<file> -DOUT=<dir> -P make_reference.cmake
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${QUERY} --eos ${EOS} --in ${STATES} --out ${OUT}/reference.csv --policy clamp
                RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "eos-query batch failed: ${rc}")
endif()
execute_process(COMMAND ${QUERY} --eos ${MALFORMED} --rho 8900 --E 1e5 RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
if(NOT rc EQUAL 2 OR NOT err MATCHES "^eos-query: error: ")
  message(FATAL_ERROR "eos-query accepted the malformed file (exit ${rc}): ${err}")
endif()
string(REGEX REPLACE "^eos-query: error: " "" err "${err}")
string(STRIP "${err}" err)
file(WRITE ${OUT}/expected_error.txt "${err}\n")
