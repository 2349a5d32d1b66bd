# One bounded libFuzzer run, for ctest (tests/fuzz/CMakeLists.txt):
#   cmake -DFUZZER=... -DCORPUS=<committed seeds> -DWORK=<scratch dir> -DSECONDS=60 [-DDICT=...] -P run_fuzzer.cmake
# New inputs are written to WORK/corpus (emptied first), never to CORPUS, which is only read;
# a crash, leak, timeout or sanitizer report leaves its input in WORK/artifacts/ and fails the test.
foreach(var FUZZER CORPUS WORK SECONDS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_fuzzer.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK}/corpus)
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
set(args -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1
         -artifact_prefix=${WORK}/artifacts/)
if(DEFINED DICT AND EXISTS ${DICT})
  list(APPEND args -dict=${DICT})
endif()
list(JOIN args " " shown)
message(STATUS "${FUZZER} ${shown} ${WORK}/corpus ${CORPUS}")
execute_process(COMMAND ${FUZZER} ${args} ${WORK}/corpus ${CORPUS} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${FUZZER} stopped with ${rc}: a finding; its input is in ${WORK}/artifacts/ "
                      "(reproduce: ${FUZZER} <input>; minimise: ${FUZZER} -minimize_crash=1 -runs=10000 <input>)")
endif()
