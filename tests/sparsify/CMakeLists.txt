rsec_test_suite(sparsify_tests LINK rsec_sparsify rsec_parallel rsec_io SOURCES figures_test.cpp method_test.cpp)

# The toy method: the command line and the Python module built again with
# its one file linked in (tests/sparsify/toy_method), and nothing else.
add_executable(rsec_with_toy ${PROJECT_SOURCE_DIR}/apps/cli/main.cpp toy_method/toy_method.cpp)
target_link_libraries(rsec_with_toy PRIVATE rsec_app_lib)
set(toy_python "")
if(RSEC_PYTHON)
  pybind11_add_module(rsec_python_with_toy NO_EXTRAS ${PROJECT_SOURCE_DIR}/apps/python/module.cpp
                      toy_method/toy_method.cpp)
  set_target_properties(rsec_python_with_toy PROPERTIES OUTPUT_NAME rsec
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/python-with-toy)
  target_link_libraries(rsec_python_with_toy PRIVATE rsec_app_common)
  set(toy_python ${CMAKE_CURRENT_BINARY_DIR}/python-with-toy)
  add_dependencies(rsec_with_toy rsec_python_with_toy)
endif()
add_test(NAME ToyMethod.ThroughSparsifyBatchAndPython
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/toy_method/toy_method_test.sh $<TARGET_FILE:rsec_with_toy> ${toy_python})
set_tests_properties(ToyMethod.ThroughSparsifyBatchAndPython PROPERTIES TIMEOUT 300)
