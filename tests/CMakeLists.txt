find_package(Catch2 2.13 REQUIRED)
include(Catch)

# Unit and validation tests of the engine, the spec layer and the wire (JSON) layer. Test cases tagged [long] are the
# slow validation runs: registered under the ctest label `long`, which the default run excludes.
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/spec/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/wire/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
add_executable(ghostflow_tests main.cpp ${TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/validation/reproduce/paper_record.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/validation/stability_map/stability_map.cpp)
target_include_directories(ghostflow_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/validation/reproduce
                           ${CMAKE_CURRENT_SOURCE_DIR}/validation/stability_map)
target_link_libraries(ghostflow_tests PRIVATE ghostflow_wire ghostflow_spec ghostflow_sim Catch2::Catch2)
target_compile_definitions(ghostflow_tests PRIVATE GHOSTFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           GHOSTFLOWD_PATH="$<TARGET_FILE:ghostflowd>")
add_dependencies(ghostflow_tests ghostflowd)

catch_discover_tests(ghostflow_tests TEST_SPEC "~[long]" TEST_PREFIX "unit: ")
catch_discover_tests(ghostflow_tests TEST_SPEC "[long]" TEST_PREFIX "long: " PROPERTIES LABELS long)

# The job store (server/store) against real SQLite files, without a daemon.
file(GLOB STORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/store/*.cpp)
add_executable(ghostflow_store_tests main.cpp ${STORE_TEST_SOURCES})
target_link_libraries(ghostflow_store_tests PRIVATE ghostflow_store Catch2::Catch2)
target_compile_definitions(ghostflow_store_tests PRIVATE GHOSTFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(ghostflow_store_tests TEST_PREFIX "store: ")

# Tokens and the access policy (server/auth) against real SQLite files, without a daemon.
file(GLOB AUTH_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/auth/*.cpp)
add_executable(ghostflow_auth_tests main.cpp ${AUTH_TEST_SOURCES})
target_link_libraries(ghostflow_auth_tests PRIVATE ghostflow_auth Catch2::Catch2)
catch_discover_tests(ghostflow_auth_tests TEST_PREFIX "auth: ")

# Pieces of the daemon that stand alone (tests/http: the connection caps; tests/server: log
# quoting; tests/api: the snapshot listing and formats), compiled from their sources, without a daemon.
find_package(Threads REQUIRED)
file(GLOB SERVER_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/http/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/server/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/plan/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/api/*.cpp)
add_executable(ghostflow_server_tests main.cpp ${SERVER_UNIT_TEST_SOURCES}
               ${PROJECT_SOURCE_DIR}/server/http/connection_limits.cpp ${PROJECT_SOURCE_DIR}/server/log_text.cpp
               ${PROJECT_SOURCE_DIR}/server/http/request_origin.cpp ${PROJECT_SOURCE_DIR}/server/plan/error_model.cpp
               ${PROJECT_SOURCE_DIR}/server/api/snapshot_listing.cpp ${PROJECT_SOURCE_DIR}/server/api/snapshot_formats.cpp)
target_include_directories(ghostflow_server_tests PRIVATE ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(ghostflow_server_tests PRIVATE Catch2::Catch2 Threads::Threads)
catch_discover_tests(ghostflow_server_tests TEST_PREFIX "server: ")

# The reproduction record of the paper (README "Validation"): runs schema/examples/paper and writes
# the Markdown table. A tool, not a test: see the README for how long it takes.
add_executable(ghostflow_reproduce validation/reproduce/reproduce_paper.cpp validation/reproduce/paper_record.cpp)
target_link_libraries(ghostflow_reproduce PRIVATE ghostflow_wire ghostflow_spec ghostflow_sim CLI11::CLI11)
target_include_directories(ghostflow_reproduce PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/validation/reproduce)

# The stability map (README "Stability"): every cell of shape x beta x G x integrator, printed as
# the Markdown table. A tool, not a test: the long test runs a sample of its cells.
add_executable(ghostflow_stability_map validation/stability_map/stability_map_main.cpp
               validation/stability_map/stability_map.cpp)
target_link_libraries(ghostflow_stability_map PRIVATE ghostflow_sim CLI11::CLI11)

# The JSON Schemas (tests/schema) and the command-line client (tests/cli).
add_subdirectory(schema)
add_subdirectory(cli)

# Every Catch2 test case must be runnable by its ctest name (check_test_names.cmake says why).
set(GHOSTFLOW_CATCH_BINARIES "")
foreach(target ghostflow_tests ghostflow_store_tests ghostflow_server_tests ghostflow_integration_tests
               ghostflow_cli_tests ghostflow_cli_integration_tests)
  if(TARGET ${target})
    list(APPEND GHOSTFLOW_CATCH_BINARIES "$<TARGET_FILE:${target}>")
  endif()
endforeach()
list(JOIN GHOSTFLOW_CATCH_BINARIES "|" GHOSTFLOW_CATCH_BINARIES)
add_test(NAME "test names: every Catch2 test case is runnable by its ctest name"
         COMMAND ${CMAKE_COMMAND} "-DBINARIES=${GHOSTFLOW_CATCH_BINARIES}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.cmake)

# Integration tests: the real ghostflowd on an ephemeral loopback port with a fresh data directory,
# driven over raw HTTP (tests/integration/). One daemon per test case, so they may run in parallel.
find_package(Boost 1.81 REQUIRED)
find_package(Threads REQUIRED)
file(GLOB INTEGRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration/*.cpp)
add_executable(ghostflow_integration_tests main.cpp ${INTEGRATION_SOURCES})
# ghostflow_store: a test edits the store between two daemon runs (a job's end moved into the past).
target_link_libraries(ghostflow_integration_tests PRIVATE Catch2::Catch2 Boost::headers nlohmann_json::nlohmann_json
                      Threads::Threads ghostflow_store)
target_compile_definitions(ghostflow_integration_tests PRIVATE GHOSTFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           GHOSTFLOWD_PATH="$<TARGET_FILE:ghostflowd>")
add_dependencies(ghostflow_integration_tests ghostflowd)
catch_discover_tests(ghostflow_integration_tests TEST_SPEC "[integration]" TEST_PREFIX "integration: "
                     PROPERTIES LABELS integration TIMEOUT 120)

# The web page in a real browser (tests/browser): Debian's chromium driven by playwright-core
# against a real daemon. It needs chromium, node and `npm ci` in tests/browser, which the default
# suite does not, so it is registered only on request, under the label `browser` (README: Web page).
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
