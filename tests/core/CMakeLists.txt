# A test file per core unit (core/AREA/UNIT.cpp: tests/core/UNIT_test.cpp).
file(GLOB core_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
rsec_test_suite(core_tests LINK rsec_core rsec_core_ompl SOURCES ${core_test_sources})
