find_package(Catch2 2.13 REQUIRED)
include(Catch)

# Unit and validation tests of the engine and the spec layer. Test cases tagged [long] are the
# slow validation runs: registered under the ctest label `long`, which the default run excludes.
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/spec/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
add_executable(ghostflow_tests main.cpp ${TEST_SOURCES})
target_link_libraries(ghostflow_tests PRIVATE ghostflow_wire ghostflow_spec ghostflow_sim Catch2::Catch2)
target_compile_definitions(ghostflow_tests PRIVATE GHOSTFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           GHOSTFLOWD_PATH="$<TARGET_FILE:ghostflowd>")
add_dependencies(ghostflow_tests ghostflowd)

catch_discover_tests(ghostflow_tests TEST_SPEC "~[long]" TEST_PREFIX "unit: ")
catch_discover_tests(ghostflow_tests TEST_SPEC "[long]" TEST_PREFIX "long: " PROPERTIES LABELS long)

# The JSON Schemas (tests/schema) and the command-line client (tests/cli).
add_subdirectory(schema)
add_subdirectory(cli)
