# The Python module: its pytest suite, and docs/PYTHON.md's example as written.
set(module_dir $<TARGET_FILE_DIR:rsec_python>)
add_test(NAME Python.Module COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(Python.Module PROPERTIES ENVIRONMENT "PYTHONPATH=${module_dir};RSEC_BINARY=$<TARGET_FILE:rsec>"
                                              TIMEOUT 600)
add_test(NAME Python.DocsExample COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_example_test.sh
                                         ${PROJECT_SOURCE_DIR}/docs/PYTHON.md ${module_dir} ${Python3_EXECUTABLE})
