# The generator of the built-in scenarios. Its output is committed under
# data/scenarios/; rerun with `cmake --build build --target scenarios`.
add_executable(make_scenarios tools/make_scenarios.cpp)
target_link_libraries(make_scenarios PRIVATE rsec_core)
add_custom_target(scenarios COMMAND make_scenarios ${CMAKE_CURRENT_SOURCE_DIR}/scenarios
                  DEPENDS make_scenarios COMMENT "Writing data/scenarios/")
