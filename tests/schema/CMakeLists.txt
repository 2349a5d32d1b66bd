# The JSON Schemas in schema/ against the spec layer and ghostflowd: Catch2 for the C++ side
# (parse_job, the field declarations), Debian's python3-fastjsonschema for the schema side.
add_executable(ghostflow_schema_tests ${CMAKE_CURRENT_SOURCE_DIR}/test_schema_examples.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/test_schema_agreement.cpp
               ${CMAKE_CURRENT_SOURCE_DIR}/test_schema_fields.cpp)
target_link_libraries(ghostflow_schema_tests PRIVATE ghostflow_spec ghostflow_test_main)
target_compile_definitions(ghostflow_schema_tests PRIVATE GHOSTFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ghostflow_test_pch(ghostflow_schema_tests <nlohmann/json.hpp>)
ghostflow_test_without_numerics(ghostflow_schema_tests)
catch_discover_tests(ghostflow_schema_tests TEST_PREFIX "schema: ")

# Debian's interpreter on purpose: python3-fastjsonschema is installed for it, not for a pyenv one.
set(GHOSTFLOW_SCHEMA_PYTHON /usr/bin/python3 CACHE FILEPATH "python3 with fastjsonschema, for tests/schema")
add_test(NAME "schema: examples and ghostflowd results validate against schema/*.schema.json"
         COMMAND ${GHOSTFLOW_SCHEMA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/validate_schemas.py
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:ghostflowd>)
add_test(NAME "schema: job.schema.json gives the spec layer's verdict on every agreement case"
         COMMAND ${GHOSTFLOW_SCHEMA_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/schema_agrees_with_spec.py ${PROJECT_SOURCE_DIR})

# schema/job.schema.json and the series and final blocks of schema/result.schema.json are generated.
add_test(NAME "schema: the committed schemas are what ghostflowd schema writes"
         COMMAND $<TARGET_FILE:ghostflowd> schema --check ${PROJECT_SOURCE_DIR}/schema)
