# The command-line client. Unit tests (test_*.cpp) of its parts: URL and argument parsing, tables,
# summaries, the SVG plot, error reports; they need no daemon. The integration test
# (integration_*.cpp) runs the real `ghostflow` binary against a real `ghostflowd serve` on loopback.
file(GLOB CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(ghostflow_cli_tests ${CLI_TEST_SOURCES})
target_link_libraries(ghostflow_cli_tests PRIVATE ghostflow_cli ghostflow_test_main)
target_compile_definitions(ghostflow_cli_tests PRIVATE GHOSTFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ghostflow_test_pch(ghostflow_cli_tests <nlohmann/json.hpp>)
ghostflow_test_without_numerics(ghostflow_cli_tests)
catch_discover_tests(ghostflow_cli_tests TEST_PREFIX "cli: ")

file(GLOB CLI_INTEGRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration_*.cpp)
if(CLI_INTEGRATION_SOURCES)
  find_package(Threads REQUIRED)
  add_executable(ghostflow_cli_integration_tests ${CLI_INTEGRATION_SOURCES})
  # Boost.Process (header-only, on std::filesystem and Asio) runs the binaries.
  target_link_libraries(ghostflow_cli_integration_tests PRIVATE nlohmann_json::nlohmann_json ghostflow_boost Threads::Threads
                        ghostflow_test_main)
  target_compile_definitions(ghostflow_cli_integration_tests PRIVATE GHOSTFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             GHOSTFLOWD_PATH="$<TARGET_FILE:ghostflowd>" GHOSTFLOW_CLI_PATH="$<TARGET_FILE:ghostflow>")
  add_dependencies(ghostflow_cli_integration_tests ghostflowd ghostflow)
  ghostflow_test_pch(ghostflow_cli_integration_tests <nlohmann/json.hpp>)
  ghostflow_test_without_numerics(ghostflow_cli_integration_tests)
  catch_discover_tests(ghostflow_cli_integration_tests TEST_PREFIX "cli integration: "
                       PROPERTIES ENVIRONMENT "${GHOSTFLOW_TEST_ENVIRONMENT}")
endif()
