rsec_test_suite(apps_tests LINK rsec_app_lib SOURCES batch_dispatch_test.cpp batch_tables_test.cpp batch_test.cpp cli_test.cpp)
target_compile_definitions(apps_tests PRIVATE RSEC_BINARY="$<TARGET_FILE:rsec>")
add_dependencies(apps_tests rsec)

# The batch split across processes: shards always, MPI when built with it.
set(cluster_test ${CMAKE_CURRENT_SOURCE_DIR}/mpi/batch_cluster_test.sh)
add_test(NAME BatchCluster.Shards COMMAND bash ${cluster_test} shards $<TARGET_FILE:rsec>)
if(RSEC_MPI)
  add_test(NAME BatchCluster.Mpi COMMAND bash ${cluster_test} mpi $<TARGET_FILE:rsec>)
endif()
set_tests_properties(BatchCluster.Shards PROPERTIES TIMEOUT 600)
