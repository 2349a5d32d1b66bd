# ghostflow: the command-line client. Everything but main() is a library, so that tests/cli can
# test the parsing, the tables and the plot without a daemon.
find_package(Boost 1.81 REQUIRED)
find_package(Threads REQUIRED)

file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(ghostflow_cli STATIC ${CLI_SOURCES})
target_include_directories(ghostflow_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ghostflow_cli PUBLIC nlohmann_json::nlohmann_json CLI11::CLI11 Boost::headers Threads::Threads)
# Boost.URL is compiled into this library from its header-only sources (boost_url_src.cpp).
target_compile_definitions(ghostflow_cli PUBLIC BOOST_URL_NO_LIB)

add_executable(ghostflow ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(ghostflow PRIVATE ghostflow_cli)
install(TARGETS ghostflow)
