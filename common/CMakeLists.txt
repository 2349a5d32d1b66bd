# The engine: FFTW, Eigen, OpenMP and the standard library only (no JSON, HTTP or SQLite). Its
# folders are its layers: fluid, coupling, membrane, time, diagnostics, run, reference (and the
# scene and state types they share at the top).
file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
add_library(ghostflow_sim STATIC ${SIM_SOURCES})
target_include_directories(ghostflow_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ghostflow_sim PUBLIC Eigen3::Eigen PkgConfig::FFTW3 ${FFTW3_OMP_LIB} OpenMP::OpenMP_CXX)
# The engine never reads errno after a math call nor the floating-point exception flags: without
# -fno-math-errno sqrt keeps a scalar errno branch, and without -fno-trapping-math floor is not
# vectorised, which stops the elastic element loop and the kernel weights from vectorising.
# Neither changes a computed value.
target_compile_options(ghostflow_sim PRIVATE -O3 -march=x86-64-v2 -fno-math-errno -fno-trapping-math)

# The job-spec layer: JSON -> validated Scene.
file(GLOB SPEC_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/spec/*.cpp)
add_library(ghostflow_spec STATIC ${SPEC_SOURCES})
target_include_directories(ghostflow_spec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ghostflow_spec PUBLIC ghostflow_sim nlohmann_json::nlohmann_json)

# JSON shapes exchanged between daemon and clients (result, status, progress).
file(GLOB WIRE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wire/*.cpp)
add_library(ghostflow_wire STATIC ${WIRE_SOURCES})
target_include_directories(ghostflow_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ghostflow_wire PUBLIC ghostflow_spec nlohmann_json::nlohmann_json)

# Boost.Asio, Beast and URL compiled once, in their separate-compilation modes, for the daemon,
# the CLI and the tests: every file that includes them then parses and optimises only the
# templates it uses, not the libraries' own code again (docs/operations.md#build-time).
find_package(Boost 1.81 REQUIRED)
find_package(Threads REQUIRED)
file(GLOB BOOST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/boost/*.cpp)
add_library(ghostflow_boost STATIC ${BOOST_SOURCES})
target_compile_definitions(ghostflow_boost PUBLIC BOOST_ASIO_SEPARATE_COMPILATION BOOST_BEAST_SEPARATE_COMPILATION
                           BOOST_URL_NO_LIB)
target_link_libraries(ghostflow_boost PUBLIC Boost::headers Threads::Threads)
