# ctest runs each Catch2 test case by its name (catch_discover_tests). A name with ';' in it is
# split by CMake's list syntax, and one with '"' is mangled: either way ctest then runs a filter
# that matches nothing, Catch2 v2 reports "No tests ran" with exit status 0, and the test passes
# without running. This fails instead, naming each such test case.
# Usage: cmake -DBINARIES=a|b|c -P check_test_names.cmake
string(REPLACE "|" ";" binaries "${BINARIES}")
set(bad "")
foreach(binary IN LISTS binaries)
  execute_process(COMMAND ${binary} --list-test-names-only OUTPUT_VARIABLE names RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 AND rc LESS 0)
    message(FATAL_ERROR "${binary} --list-test-names-only failed: ${rc}")
  endif()
  # Read line by line without letting CMake split at ';': escape it first.
  string(REPLACE ";" "<SEMICOLON>" names "${names}")
  string(REPLACE "\n" ";" lines "${names}")
  foreach(line IN LISTS lines)
    if(line MATCHES "<SEMICOLON>" OR line MATCHES "\"")
      string(REPLACE "<SEMICOLON>" ";" line "${line}")
      string(APPEND bad "\n  ${binary}: ${line}")
    endif()
  endforeach()
endforeach()
if(bad)
  message(FATAL_ERROR "test case names that ctest cannot run (no ';' or '\"' in a name):${bad}")
endif()
