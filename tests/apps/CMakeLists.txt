rsec_test_suite(apps_tests batch_test.cpp cli_test.cpp)
target_link_libraries(apps_tests PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(apps_tests PRIVATE RSEC_BINARY="$<TARGET_FILE:rsec>")
add_dependencies(apps_tests rsec)
