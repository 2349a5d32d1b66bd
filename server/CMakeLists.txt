file(GLOB SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ghostflowd ${SERVER_SOURCES})
target_link_libraries(ghostflowd PRIVATE ghostflow_wire ghostflow_spec ghostflow_sim CLI11::CLI11 spdlog::spdlog)
install(TARGETS ghostflowd)

if(GHOSTFLOW_BUILD_BENCH)
  add_executable(ghostflow_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/step_cost_bench.cpp)
  target_link_libraries(ghostflow_bench PRIVATE ghostflow_sim)
endif()
