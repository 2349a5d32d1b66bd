find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)  # libcrypto: the tokens' random bytes and SHA-256

# Embedded resources: the SQL migrations (schema/sql/NNN_*.sql, applied in order of NNN) are
# compiled into the daemon, so that it never reads the source tree at run time (the job schema it
# serves is generated from the declarations, spec/job_schema.hpp). The globs are re-checked at build time; an edit of any
# file re-runs this step.
file(GLOB GHOSTFLOW_MIGRATIONS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/schema/sql/*.sql)
list(SORT GHOSTFLOW_MIGRATIONS)
set(GHOSTFLOW_MIGRATION_ENTRIES "")
set(expected_version 1)
foreach(file IN LISTS GHOSTFLOW_MIGRATIONS)
  get_filename_component(name ${file} NAME)
  if(NOT name MATCHES "^([0-9]+)_[A-Za-z0-9_]+\\.sql$")
    message(FATAL_ERROR "schema/sql/${name}: migrations are named NNN_what.sql (e.g. 002_add_owner.sql)")
  endif()
  math(EXPR version "${CMAKE_MATCH_1}")
  if(NOT version EQUAL expected_version)
    message(FATAL_ERROR "schema/sql/${name}: expected migration ${expected_version} next (versions count from 1 without gaps)")
  endif()
  math(EXPR expected_version "${version} + 1")
  file(READ ${file} sql)
  string(APPEND GHOSTFLOW_MIGRATION_ENTRIES "    {${version}, \"${name}\", R\"ghostflow_sql(${sql})ghostflow_sql\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/embedded_resources.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_resources.hpp @ONLY)

# The web page (server/web/, with its vendored plotting library) and the example jobs
# (schema/examples/, served by GET /v1/examples) are compiled in the same way.
include(${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake)
file(GLOB_RECURSE GHOSTFLOW_WEB_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
list(SORT GHOSTFLOW_WEB_FILES)
ghostflow_embed_files(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_web_files.cpp FUNCTION web_files
                      BASE ${CMAKE_CURRENT_SOURCE_DIR}/web FILES ${GHOSTFLOW_WEB_FILES})
file(GLOB GHOSTFLOW_EXAMPLE_JOBS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/schema/examples/*.json
     ${PROJECT_SOURCE_DIR}/schema/examples/paper/*.json)
list(SORT GHOSTFLOW_EXAMPLE_JOBS)
ghostflow_embed_files(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_example_jobs.cpp FUNCTION example_jobs
                      BASE ${PROJECT_SOURCE_DIR}/schema/examples FILES ${GHOSTFLOW_EXAMPLE_JOBS})

# The job store (SQLite, migrations embedded) is a library of its own, so that tests/store can
# test it without a daemon.
file(GLOB STORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/store/*.cpp)
add_library(ghostflow_store STATIC ${STORE_SOURCES})
target_include_directories(ghostflow_store PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ghostflow_store PUBLIC SQLite::SQLite3 PRIVATE spdlog::spdlog)

# Tokens and who may do what (server/auth), on top of the store: a library too, for tests/auth.
file(GLOB AUTH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/auth/*.cpp)
add_library(ghostflow_auth STATIC ${AUTH_SOURCES})
target_include_directories(ghostflow_auth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ghostflow_auth PUBLIC ghostflow_store PRIVATE OpenSSL::Crypto ghostflow_boost)

file(GLOB_RECURSE SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SERVER_SOURCES EXCLUDE REGEX "/store/")
list(FILTER SERVER_SOURCES EXCLUDE REGEX "/auth/")
# The web page and the example jobs as a library of their own: the daemon and the API's fuzz
# target (tests/fuzz) link the same generated files.
add_library(ghostflow_embedded_files STATIC ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_web_files.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_example_jobs.cpp)
target_include_directories(ghostflow_embedded_files PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(ghostflowd ${SERVER_SOURCES})
target_compile_definitions(ghostflowd PRIVATE GHOSTFLOW_VERSION="${PROJECT_VERSION}")
target_include_directories(ghostflowd PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ghostflowd PRIVATE ghostflow_embedded_files ghostflow_auth ghostflow_store ghostflow_wire ghostflow_spec ghostflow_sim CLI11::CLI11
                      spdlog::spdlog ghostflow_boost SQLite::SQLite3 Threads::Threads)
install(TARGETS ghostflowd)

