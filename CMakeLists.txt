cmake_minimum_required(VERSION 3.25)
project(rsec VERSION 0.2.0 LANGUAGES C CXX)  # C: FindHDF5 probes with a C compiler

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(RSEC_SANITIZE "" CACHE STRING "Build with the given sanitizers (address,undefined or thread)")
option(RSEC_BUILD_PERF "Build the Google Benchmark suites under perf/" ON)
option(RSEC_BUILD_TESTS "Build the GoogleTest suites under tests/" ON)
option(RSEC_FUZZ "Build the libFuzzer targets under tests/fuzz (clang; see scripts/fuzz.sh)" OFF)

add_compile_options(-Wall -Wextra)
# -g1: line tables, enough for the sanitizers' and fuzzers' stack traces, at
# a fraction of full debug information's compile time. -O1 (after the build
# type's -O2, so it wins): the sanitizers' own advice, and GCC's UBSan at -O2
# takes 1.7x its compile time (43 s against 26 s for one command's file).
if(RSEC_SANITIZE)
  add_compile_options(-fsanitize=${RSEC_SANITIZE} -fno-omit-frame-pointer -g1 -O1)
  add_link_options(-fsanitize=${RSEC_SANITIZE})
endif()
if(RSEC_FUZZ)
  # Coverage instrumentation everywhere; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
find_package(TBB REQUIRED)
find_package(assimp REQUIRED)
find_package(urdfdom REQUIRED)  # robots (io/urdf_robot)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)  # SRDF files; urdfdom's own XML parser
find_library(YAML_CPP_LIBRARY yaml-cpp REQUIRED)  # MoveIt's planning scenes and requests (io/moveit_yaml)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
# `rsec batch` under mpirun/srun (docs/CLUSTER.md); on by default when found.
find_package(MPI COMPONENTS CXX QUIET)
option(RSEC_MPI "Build rsec batch with MPI (Open MPI: libopenmpi-dev)" ${MPI_CXX_FOUND})
if(RSEC_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "RSEC_MPI=ON but no MPI found: install libopenmpi-dev or configure with -DRSEC_MPI=OFF")
endif()
# The Python module (apps/python, docs/PYTHON.md): on by default, not in
# sanitizer or fuzz builds (python3 itself is not instrumented).
# Debian's interpreter, which sees python3-numpy and python3-pytest (a python3
# earlier on PATH, e.g. pyenv's, may not).
if(EXISTS /usr/bin/python3 AND NOT DEFINED Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND AND Python3_FOUND AND NOT RSEC_SANITIZE AND NOT RSEC_FUZZ)
  set(rsec_python_default ON)
else()
  set(rsec_python_default OFF)
endif()
option(RSEC_PYTHON "Build the Python module rsec (pybind11-dev)" ${rsec_python_default})
if(RSEC_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "RSEC_PYTHON=ON but pybind11 was not found: install pybind11-dev or configure with -DRSEC_PYTHON=OFF")
  endif()
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static libraries go into the module
endif()

# OMPL 1.5 exports variables, not a target.
add_library(ompl_imported INTERFACE)
target_include_directories(ompl_imported SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(ompl_imported INTERFACE ${OMPL_LIBRARIES})

include(GNUInstallDirs)
# Where the built-in scenarios are found: the source tree, then the install.
set(RSEC_DATA_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/data:${CMAKE_INSTALL_FULL_DATADIR}/rsec")

add_subdirectory(core)
add_subdirectory(parallel)
add_subdirectory(io)
add_subdirectory(sparsify)
add_subdirectory(apps)
add_subdirectory(data)

if(RSEC_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(RSEC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RSEC_BUILD_PERF AND NOT RSEC_FUZZ)
  add_subdirectory(perf)
endif()

# The library for other projects: find_package(rsec [COMPONENTS ...]) gives
# rsec::core (Eigen, FCL), rsec::parallel (TBB), rsec::io (assimp, urdfdom;
# HDF5 and tinyxml are linked by path) and rsec::sparsify (the methods by
# name; with core's OMPL part, for SPARS2, linked by path), each with only
# its own dependencies (tests/consumer has a project using core alone and
# one using all four). io's OMPL part (the interop) is not installed.
include(CMakePackageConfigHelpers)
foreach(layer core parallel io sparsify)
  install(TARGETS rsec_${layer} EXPORT rsec-${layer}-targets)
  install(DIRECTORY ${layer}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT rsec-${layer}-targets NAMESPACE rsec:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rsec)
endforeach()
install(TARGETS rsec_core_ompl ompl_imported EXPORT rsec-sparsify-targets)
install(DIRECTORY core/ompl/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/scenarios data/robots DESTINATION ${CMAKE_INSTALL_DATADIR}/rsec)
configure_package_config_file(cmake/rsecConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/rsecConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rsec)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rsecConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rsecConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/rsecConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rsec)
