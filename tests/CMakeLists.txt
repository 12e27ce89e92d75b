find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per layer folder; each test file is one concept.
function(rsec_test_suite name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
  target_link_libraries(${name} PRIVATE GTest::gtest_main rsec_core rsec_parallel rsec_io ompl_imported)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(parallel)
add_subdirectory(apps)
add_subdirectory(fuzz)
