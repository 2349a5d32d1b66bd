find_package(Catch2 2.13 REQUIRED)
include(Catch)

# Catch2's main and runner (CATCH_CONFIG_MAIN, the costliest file of any suite) compiled once for
# every test executable, instead of once per executable.
add_library(ghostflow_test_main STATIC main.cpp)
target_link_libraries(ghostflow_test_main PUBLIC Catch2::Catch2)
# The runner's speed does not matter and -O1 compiles it in two thirds of the time of -O3.
target_compile_options(ghostflow_test_main PRIVATE -O1)

# Precompiled headers for the test executables: Catch2, and nlohmann/json where named, parsed once
# per executable instead of in every test file (docs/operations.md#build-time). Off by default under ccache:
# it cannot cache a file compiled with a precompiled header unless its sloppiness setting allows
# it, and its hits save more than the header does.
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
  set(ghostflow_test_pch_default OFF)
else()
  set(ghostflow_test_pch_default ON)
endif()
option(GHOSTFLOW_TEST_PCH "Precompile Catch2 (and nlohmann/json) for the test executables" ${ghostflow_test_pch_default})
function(ghostflow_test_pch target)
  if(GHOSTFLOW_TEST_PCH)
    target_precompile_headers(${target} PRIVATE <catch2/catch.hpp> ${ARGN})
  endif()
endfunction()

# Test executables whose own code does no numerics (HTTP, SQLite, JSON, the CLI's text) compile at
# -O1: their Catch2 and JSON templates take about 60 % of the CPU time of -O3, and how fast the
# test code itself runs does not matter. The libraries they test keep their own flags; the engine's
# tests (ghostflow_tests) keep -O3.
function(ghostflow_test_without_numerics target)
  target_compile_options(${target} PRIVATE -O1)
endfunction()

# Unit and validation tests of the engine, the spec layer and the wire (JSON) layer. Test cases tagged [long] are the
# slow validation runs: registered under the ctest label `long`, which the default run excludes.
# tests/sim mirrors the engine's folders.
file(GLOB_RECURSE SIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/spec/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/wire/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
add_executable(ghostflow_tests ${SIM_TEST_SOURCES} ${TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/tools/reproduce/paper_record.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/tools/stability_map/stability_map.cpp)
target_include_directories(ghostflow_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sim ${CMAKE_CURRENT_SOURCE_DIR}/tools/reproduce
                           ${CMAKE_CURRENT_SOURCE_DIR}/tools/stability_map)
target_link_libraries(ghostflow_tests PRIVATE ghostflow_wire ghostflow_spec ghostflow_sim ghostflow_test_main)
target_compile_definitions(ghostflow_tests PRIVATE GHOSTFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           GHOSTFLOWD_PATH="$<TARGET_FILE:ghostflowd>")
add_dependencies(ghostflow_tests ghostflowd)
ghostflow_test_pch(ghostflow_tests <nlohmann/json.hpp>)

# ctest -j2 runs two tests at once, many of them with two OpenMP threads, on two cores: threads
# that spin at a barrier (GOMP's default) then burn the time slice of the other test's threads,
# and measured here a pair of 0.2 s tests took anything from 1 to 22 s. Waiting threads sleep.
set(GHOSTFLOW_TEST_ENVIRONMENT OMP_WAIT_POLICY=passive)
catch_discover_tests(ghostflow_tests TEST_SPEC "~[long]" TEST_PREFIX "unit: "
                     PROPERTIES ENVIRONMENT "${GHOSTFLOW_TEST_ENVIRONMENT}")
catch_discover_tests(ghostflow_tests TEST_SPEC "[long]" TEST_PREFIX "long: "
                     PROPERTIES LABELS long ENVIRONMENT "${GHOSTFLOW_TEST_ENVIRONMENT}")

# The job store (server/store) against real SQLite files, without a daemon.
file(GLOB STORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/store/*.cpp)
add_executable(ghostflow_store_tests ${STORE_TEST_SOURCES})
target_link_libraries(ghostflow_store_tests PRIVATE ghostflow_store ghostflow_test_main)
target_compile_definitions(ghostflow_store_tests PRIVATE GHOSTFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ghostflow_test_pch(ghostflow_store_tests)
ghostflow_test_without_numerics(ghostflow_store_tests)
catch_discover_tests(ghostflow_store_tests TEST_PREFIX "store: ")

# Tokens and the access policy (server/auth) against real SQLite files, without a daemon.
file(GLOB AUTH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/auth/*.cpp)
add_executable(ghostflow_auth_tests ${AUTH_TEST_SOURCES})
target_link_libraries(ghostflow_auth_tests PRIVATE ghostflow_auth ghostflow_test_main)
ghostflow_test_without_numerics(ghostflow_auth_tests)
ghostflow_test_pch(ghostflow_auth_tests)
catch_discover_tests(ghostflow_auth_tests TEST_PREFIX "auth: ")

# Pieces of the daemon that stand alone (tests/http: the connection caps; tests/server: log
# quoting; tests/api: the snapshot listing and formats; tests/server: the sbatch line, the job array's rendezvous, scontrol's answer and crash recovery's reading of a job's events), compiled from their sources, without a daemon.
find_package(Threads REQUIRED)
file(GLOB SERVER_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/http/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/server/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/plan/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/api/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/files/*.cpp)
add_executable(ghostflow_server_tests ${SERVER_UNIT_TEST_SOURCES}
               ${PROJECT_SOURCE_DIR}/server/http/connection_limits.cpp ${PROJECT_SOURCE_DIR}/server/http/reply_budget.cpp
               ${PROJECT_SOURCE_DIR}/server/log_text.cpp
               ${PROJECT_SOURCE_DIR}/server/http/request_origin.cpp ${PROJECT_SOURCE_DIR}/server/plan/error_model.cpp
               ${PROJECT_SOURCE_DIR}/server/files/snapshot_listing.cpp ${PROJECT_SOURCE_DIR}/server/api/snapshot_formats.cpp
               ${PROJECT_SOURCE_DIR}/server/files/no_follow.cpp
               ${PROJECT_SOURCE_DIR}/server/jobs/slurm_job.cpp ${PROJECT_SOURCE_DIR}/server/jobs/slurm_array.cpp
               ${PROJECT_SOURCE_DIR}/server/jobs/external_command.cpp ${PROJECT_SOURCE_DIR}/server/jobs/crash_recovery.cpp
               ${PROJECT_SOURCE_DIR}/server/jobs/job_process_protocol.cpp)
target_include_directories(ghostflow_server_tests PRIVATE ${PROJECT_SOURCE_DIR}/server)
# ghostflow_wire (and the engine under it): the job-process frames' sample and checkpoint types, and
# the error results crash recovery writes.
target_link_libraries(ghostflow_server_tests PRIVATE ghostflow_test_main ghostflow_store ghostflow_wire Threads::Threads
                      spdlog::spdlog nlohmann_json::nlohmann_json)
ghostflow_test_pch(ghostflow_server_tests)
ghostflow_test_without_numerics(ghostflow_server_tests)
catch_discover_tests(ghostflow_server_tests TEST_PREFIX "server: ")

# The tools (tests/tools): the step-cost and stiff-step benchmarks, the reproduction record and the
# stability map. Not tests: docs/results.md says what each prints and how long it takes.
if(GHOSTFLOW_BUILD_BENCH)
  add_executable(ghostflow_bench tools/bench/step_cost_bench.cpp)
  target_link_libraries(ghostflow_bench PRIVATE ghostflow_sim)
  add_executable(ghostflow_stiff_bench tools/bench/stiff_step_bench.cpp)
  target_link_libraries(ghostflow_stiff_bench PRIVATE ghostflow_sim)
endif()

# The reproduction record of the paper (docs/results.md#the-reproduction-record): runs schema/examples/paper and writes
# the Markdown table. A tool, not a test: docs/results.md says how long it takes.
add_executable(ghostflow_reproduce tools/reproduce/reproduce_paper.cpp tools/reproduce/paper_record.cpp)
target_link_libraries(ghostflow_reproduce PRIVATE ghostflow_wire ghostflow_spec ghostflow_sim CLI11::CLI11)
target_include_directories(ghostflow_reproduce PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tools/reproduce)

# The stability map (docs/results.md#the-stability-map): every cell of shape x beta x G x integrator, printed as
# the Markdown table. A tool, not a test: the long test runs a sample of its cells.
add_executable(ghostflow_stability_map tools/stability_map/stability_map_main.cpp
               tools/stability_map/stability_map.cpp)
target_link_libraries(ghostflow_stability_map PRIVATE ghostflow_sim CLI11::CLI11)

# The JSON Schemas (tests/schema) and the command-line client (tests/cli).
add_subdirectory(schema)
add_subdirectory(cli)

# The README and docs/ (tests/docs/check_docs.py): every link resolves, the README stays a front page.
add_test(NAME "docs: every link of the README and docs/ resolves, and the README stays a front page"
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.py ${PROJECT_SOURCE_DIR})

# The code's house rules (tests/layout/check_layout.py): a header for every .cpp, no function over 80
# lines outside the option tables.
add_test(NAME "layout: every .cpp has its header and no function is over 80 lines"
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_layout.py ${PROJECT_SOURCE_DIR})

# Every Catch2 test case must be runnable by its ctest name (check_test_names.cmake says why).
set(GHOSTFLOW_CATCH_BINARIES "")
foreach(target ghostflow_tests ghostflow_store_tests ghostflow_auth_tests ghostflow_server_tests ghostflow_integration_tests
               ghostflow_cli_tests ghostflow_cli_integration_tests ghostflow_schema_tests)
  if(TARGET ${target})
    list(APPEND GHOSTFLOW_CATCH_BINARIES "$<TARGET_FILE:${target}>")
  endif()
endforeach()
list(JOIN GHOSTFLOW_CATCH_BINARIES "|" GHOSTFLOW_CATCH_BINARIES)
add_test(NAME "test names: every Catch2 test case is runnable by its ctest name"
         COMMAND ${CMAKE_COMMAND} "-DBINARIES=${GHOSTFLOW_CATCH_BINARIES}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.cmake)

# Integration tests: the real ghostflowd on an ephemeral loopback port with a fresh data directory,
# driven over raw HTTP (tests/integration/). One daemon per test case, so they may run in parallel.
find_package(Threads REQUIRED)
file(GLOB INTEGRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration/*.cpp)
add_executable(ghostflow_integration_tests ${INTEGRATION_SOURCES})
# ghostflow_store: a test edits the store between two daemon runs (a job's end moved into the past).
target_link_libraries(ghostflow_integration_tests PRIVATE ghostflow_test_main ghostflow_boost nlohmann_json::nlohmann_json
                      Threads::Threads ghostflow_store)
target_compile_definitions(ghostflow_integration_tests PRIVATE GHOSTFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           GHOSTFLOWD_PATH="$<TARGET_FILE:ghostflowd>")
add_dependencies(ghostflow_integration_tests ghostflowd)
ghostflow_test_pch(ghostflow_integration_tests <nlohmann/json.hpp>)
ghostflow_test_without_numerics(ghostflow_integration_tests)
catch_discover_tests(ghostflow_integration_tests TEST_SPEC "[integration]" TEST_PREFIX "integration: "
                     PROPERTIES LABELS integration TIMEOUT 120 ENVIRONMENT "${GHOSTFLOW_TEST_ENVIRONMENT}")
# The bounded load test (test_load.cpp, tag [load]): 100 clients on loopback, latencies printed.
# Under the label `long`, so that the default suite leaves it out: ctest -R '^load:' -V runs it.
catch_discover_tests(ghostflow_integration_tests TEST_SPEC "[load]" TEST_PREFIX "load: "
                     PROPERTIES LABELS long TIMEOUT 300)

# The Slurm executor against a real one-node cluster on localhost (tests/slurm): Debian's slurmctld,
# slurmd, slurm-client and munge, started as root by start_cluster.sh as a ctest fixture. Registered
# only on request, under the label `slurm` (docs/operations.md#running-on-a-cluster).
option(GHOSTFLOW_SLURM_TESTS "Register the Slurm executor tests (need slurmctld, slurmd, slurm-client, munge; run as root)" OFF)
if(GHOSTFLOW_SLURM_TESTS)
  target_sources(ghostflow_integration_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm_executor.cpp)
  # The sweep test compares `ghostflow report` against both executors.
  target_compile_definitions(ghostflow_integration_tests PRIVATE GHOSTFLOW_CLI_PATH="$<TARGET_FILE:ghostflow>")
  add_dependencies(ghostflow_integration_tests ghostflow)
  set(GHOSTFLOW_SLURM_STATE ${CMAKE_CURRENT_BINARY_DIR}/slurm-cluster)
  add_test(NAME "slurm: start the one-node cluster" COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/start_cluster.sh ${GHOSTFLOW_SLURM_STATE})
  add_test(NAME "slurm: stop the one-node cluster" COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/stop_cluster.sh ${GHOSTFLOW_SLURM_STATE})
  set_tests_properties("slurm: start the one-node cluster" PROPERTIES FIXTURES_SETUP slurm_cluster LABELS slurm TIMEOUT 120)
  set_tests_properties("slurm: stop the one-node cluster" PROPERTIES FIXTURES_CLEANUP slurm_cluster LABELS slurm)
  catch_discover_tests(ghostflow_integration_tests TEST_SPEC "[slurm]" TEST_PREFIX "slurm: "
                       PROPERTIES LABELS slurm TIMEOUT 300 FIXTURES_REQUIRED slurm_cluster
                                  ENVIRONMENT SLURM_CONF=${GHOSTFLOW_SLURM_STATE}/slurm.conf)
endif()

# The web page in a real browser (tests/browser): Debian's chromium driven by playwright-core
# against a real daemon. It needs chromium, node and `npm ci` in tests/browser, which the default
# suite does not, so it is registered only on request, under the label `browser` (docs/operations.md#web-page).
option(GHOSTFLOW_BROWSER_TESTS "Register the browser test of the web page (needs chromium and tests/browser/node_modules)" OFF)
if(GHOSTFLOW_BROWSER_TESTS)
  find_program(NODE_EXECUTABLE node REQUIRED)
  add_test(NAME "browser: the web page against a real daemon"
           COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/browser_test.mjs $<TARGET_FILE:ghostflowd>
                   ${CMAKE_CURRENT_BINARY_DIR}/browser/screenshots)
  set_tests_properties("browser: the web page against a real daemon" PROPERTIES LABELS browser TIMEOUT 900)
endif()

# Fuzzing (tests/fuzz): libFuzzer targets on the job parser and on the API's request handling, with
# bounded runs under the ctest label `fuzz`. Needs clang; it instruments the project libraries in
# this build tree with ASan and UBSan, so keep it to a build directory of its own (build-fuzz).
option(GHOSTFLOW_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(GHOSTFLOW_FUZZ)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_subdirectory(fuzz)
  else()
    message(WARNING "GHOSTFLOW_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++); the fuzz targets are left out")
  endif()
endif()
