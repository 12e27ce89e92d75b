rsec_test_suite(apps_tests LINK rsec_app_lib SOURCES batch_tables_test.cpp batch_test.cpp cli_test.cpp)
target_compile_definitions(apps_tests PRIVATE RSEC_BINARY="$<TARGET_FILE:rsec>")
add_dependencies(apps_tests rsec)
