rsec_test_suite(apps_tests LINK rsec_app_lib SOURCES batch_dispatch_test.cpp batch_tables_test.cpp ompl_generator_test.cpp
                batch_test.cpp batch_methods_test.cpp bench_test.cpp changed_scene_test.cpp cli_test.cpp first_contact_test.cpp import_test.cpp plan_test.cpp ompl_interop_test.cpp view_page_test.cpp)
target_compile_definitions(apps_tests PRIVATE RSEC_BINARY="$<TARGET_FILE:rsec>" RSEC_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_dependencies(apps_tests rsec)

# The batch split across processes: shards always, MPI when built with it.
set(cluster_test ${CMAKE_CURRENT_SOURCE_DIR}/batch_cluster_test.sh)
add_test(NAME BatchCluster.Shards COMMAND bash ${cluster_test} shards $<TARGET_FILE:rsec>)
if(RSEC_MPI)
  add_test(NAME BatchCluster.Mpi COMMAND bash ${cluster_test} mpi $<TARGET_FILE:rsec>)
endif()
set_tests_properties(BatchCluster.Shards PROPERTIES TIMEOUT 600)
add_test(NAME PythonExample COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python_example_test.sh $<TARGET_FILE:rsec>
                                    ${PROJECT_SOURCE_DIR}/docs/FORMAT.md)
add_test(NAME View.InChromium COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view_test.sh $<TARGET_FILE:rsec>)
