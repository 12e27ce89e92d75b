rsec_test_suite(apps_tests batch_tables_test.cpp batch_test.cpp cli_test.cpp)
target_link_libraries(apps_tests PRIVATE rsec_app_lib)
target_compile_definitions(apps_tests PRIVATE RSEC_BINARY="$<TARGET_FILE:rsec>")
add_dependencies(apps_tests rsec)
