find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per layer folder, linking only that layer (with those it
# builds on): core's tests build without TBB, HDF5 or assimp. Each test file
# is one concept.
function(rsec_test_suite name)
  cmake_parse_arguments(T "" "" "LINK;SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${T_LINK})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(parallel)
add_subdirectory(sparsify)
add_subdirectory(apps)
add_subdirectory(fuzz)
if(RSEC_PYTHON)
  add_subdirectory(python)
endif()
