# The rsec command line: no algorithm here, only wiring and printing.
add_library(rsec_app_lib STATIC batch_dispatch.cpp batch_mpi.cpp batch_plan.cpp batch_plots.cpp batch_report.cpp batch_rows.cpp batch_tables.cpp batch_runner.cpp cmd_batch.cpp cmd_evaluate.cpp cmd_generate.cpp cmd_roadmap.cpp cmd_scenario.cpp cmd_sparsify.cpp commands.cpp console.cpp json_records.cpp
            roadmap_cache.cpp roadmap_files.cpp)
target_include_directories(rsec_app_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rsec_app_lib PUBLIC rsec_core rsec_parallel rsec_io CLI11::CLI11 nlohmann_json::nlohmann_json)
if(RSEC_MPI)
  target_link_libraries(rsec_app_lib PRIVATE MPI::MPI_CXX)
  target_compile_definitions(rsec_app_lib PRIVATE RSEC_HAVE_MPI)
endif()

add_executable(rsec main.cpp)
target_link_libraries(rsec PRIVATE rsec_app_lib)
