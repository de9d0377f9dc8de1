cmake_minimum_required(VERSION 3.18...4.5)

# The version is written once, in pyproject.toml. scikit-build-core passes it in;
# a plain CMake configure reads it from the file.
if(DEFINED SKBUILD_PROJECT_VERSION)
  set(TIMEJERK_VERSION "${SKBUILD_PROJECT_VERSION}")
else()
  file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/pyproject.toml" _tj_version_line
       REGEX "^version = \"[^\"]+\"")
  string(REGEX REPLACE "^version = \"([^\"]+)\"" "\\1" TIMEJERK_VERSION "${_tj_version_line}")
endif()

project(timejerk VERSION ${TIMEJERK_VERSION} LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TIMEJERK_BUILD_PYTHON "Build the pybind11 module timejerk._core" OFF)
option(TIMEJERK_BUILD_TESTS "Build the GoogleTest suite and register it with ctest" OFF)
option(TIMEJERK_BUILD_EXAMPLES "Build the C++ example binary timejerk_example" ON)
option(TIMEJERK_BUILD_BENCHMARKS "Build the C++ benchmark binaries (benchmarks/cpp/*.cpp)" OFF)

# ---- system dependencies (Debian: libeigen3-dev liborocos-kdl-dev liburdfdom-dev libnlopt-cxx-dev) ----
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# orocos_kdl's config sets variables only; make an imported target of our own.
find_package(orocos_kdl REQUIRED)
find_library(TIMEJERK_KDL_LIBRARY NAMES ${orocos_kdl_LIBRARIES} orocos-kdl REQUIRED)
find_path(TIMEJERK_KDL_INCLUDE_DIR NAMES kdl/chain.hpp REQUIRED)
add_library(timejerk_kdl INTERFACE)
target_link_libraries(timejerk_kdl INTERFACE ${TIMEJERK_KDL_LIBRARY} Eigen3::Eigen)
target_include_directories(timejerk_kdl SYSTEM INTERFACE ${TIMEJERK_KDL_INCLUDE_DIR})

# urdfdom's config rejects a version argument.
find_package(urdfdom REQUIRED)

# NLopt (the SQP planner). Debian's libnlopt-cxx-dev ships two configs named NLopt
# (cmake/nlopt: target NLopt::nlopt, cmake/nlopt_cxx: NLopt::nlopt_cxx); nlopt.hpp is a header
# over the C API, so either library serves.
find_package(NLopt 2.6 CONFIG REQUIRED)
if(TARGET NLopt::nlopt_cxx)
  set(TIMEJERK_NLOPT_TARGET NLopt::nlopt_cxx)
elseif(TARGET NLopt::nlopt)
  set(TIMEJERK_NLOPT_TARGET NLopt::nlopt)
else()
  message(FATAL_ERROR "NLopt found at ${NLopt_DIR} but it defines neither NLopt::nlopt_cxx nor NLopt::nlopt")
endif()

# ---- the core library ----
# One folder per domain (cpp/src/<domain>/, private headers beside their .cpp).
file(GLOB_RECURSE TIMEJERK_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cpp/src/*.cpp")
add_library(timejerk_core STATIC ${TIMEJERK_CORE_SOURCES})
add_library(timejerk::core ALIAS timejerk_core)
target_include_directories(timejerk_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/cpp/include"
  PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/cpp/src")
target_compile_definitions(timejerk_core PUBLIC TIMEJERK_VERSION="${TIMEJERK_VERSION}")
target_link_libraries(timejerk_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE timejerk_kdl ${urdfdom_LIBRARIES} ${TIMEJERK_NLOPT_TARGET})
target_include_directories(timejerk_core SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(timejerk_core PRIVATE -Wall -Wextra -Wpedantic)
endif()

# ---- the Python extension timejerk._core ----
if(TIMEJERK_BUILD_PYTHON)
  # Python first, or CMake may pick Debian's old pybind11 2.10.
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 3.0 CONFIG REQUIRED)
  file(GLOB TIMEJERK_BINDING_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cpp/bindings/*.cpp")
  pybind11_add_module(_core MODULE ${TIMEJERK_BINDING_SOURCES})
  target_link_libraries(_core PRIVATE timejerk::core)
  install(TARGETS _core LIBRARY DESTINATION timejerk)
endif()

# ---- example binary ----
if(TIMEJERK_BUILD_EXAMPLES)
  add_executable(timejerk_example cpp/examples/timejerk_example.cpp)
  target_link_libraries(timejerk_example PRIVATE timejerk::core)
  target_compile_definitions(timejerk_example PRIVATE
    TIMEJERK_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

# ---- tests (GoogleTest through ctest) ----
if(TIMEJERK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB TIMEJERK_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/cpp/*.cpp")
  add_executable(timejerk_tests ${TIMEJERK_TEST_SOURCES})
  target_link_libraries(timejerk_tests PRIVATE timejerk::core GTest::gtest GTest::gtest_main)
  # The unit tests also reach the private headers (random, thread pool, breeding) in cpp/src.
  target_include_directories(timejerk_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/cpp/src")
  target_compile_definitions(timejerk_tests PRIVATE
    TIMEJERK_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(timejerk_tests DISCOVERY_TIMEOUT 60)
  if(TIMEJERK_BUILD_EXAMPLES)
    add_test(NAME timejerk_example COMMAND timejerk_example)
  endif()
endif()

# ---- C++ benchmarks: one binary per benchmarks/cpp/<name>.cpp, run by benchmarks/run_all.py ----
if(TIMEJERK_BUILD_BENCHMARKS)
  file(GLOB TIMEJERK_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/cpp/*.cpp")
  foreach(src ${TIMEJERK_BENCH_SOURCES})
    get_filename_component(name "${src}" NAME_WE)
    add_executable(${name} "${src}")
    target_link_libraries(${name} PRIVATE timejerk::core)
    target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/cpp/src")
    target_compile_definitions(${name} PRIVATE TIMEJERK_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()
endif()
