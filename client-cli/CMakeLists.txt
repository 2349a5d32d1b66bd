# ghostflow: the command-line client. Everything but main() is a library, so that tests/cli can
# test the parsing, the tables and the plot without a daemon.
find_package(Threads REQUIRED)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(ghostflow_cli STATIC ${CLI_SOURCES})
target_include_directories(ghostflow_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# ghostflow_wire: the JSON shapes the daemon writes, read by the same code (no guessing of names).
target_link_libraries(ghostflow_cli PUBLIC ghostflow_wire nlohmann_json::nlohmann_json CLI11::CLI11 ghostflow_boost
                      Threads::Threads)

add_executable(ghostflow ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(ghostflow PRIVATE ghostflow_cli)
install(TARGETS ghostflow)
