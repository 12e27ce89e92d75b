# The rsec command line: no algorithm here, only wiring and printing.
add_library(rsec_app_lib STATIC batch_dispatch.cpp batch_mpi.cpp batch_plan.cpp batch_plots.cpp batch_report.cpp batch_rows.cpp batch_tables.cpp batch_runner.cpp cmd_batch.cpp cmd_evaluate.cpp cmd_generate.cpp cmd_interop.cpp cmd_roadmap.cpp cmd_scenario.cpp cmd_sparsify.cpp cmd_view.cpp commands.cpp console.cpp json_records.cpp
            roadmap_cache.cpp roadmap_files.cpp sparsifiers.cpp view_page.cpp ${CMAKE_CURRENT_BINARY_DIR}/view_template.cpp)
# The viewer's page is compiled in; three.js is read from Debian's libjs-three when a page is written.
file(READ view_template.html RSEC_VIEW_TEMPLATE)
configure_file(view_template.cpp.in view_template.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS view_template.html)
set(RSEC_THREE_JS "/usr/share/javascript/three/three.min.js" CACHE FILEPATH "three.js that rsec view embeds")
target_include_directories(rsec_app_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rsec_app_lib PRIVATE RSEC_THREE_JS="${RSEC_THREE_JS}")
target_link_libraries(rsec_app_lib PUBLIC rsec_core rsec_core_ompl rsec_parallel rsec_io rsec_io_ompl CLI11::CLI11 nlohmann_json::nlohmann_json)
if(RSEC_MPI)
  target_link_libraries(rsec_app_lib PRIVATE MPI::MPI_CXX)
  target_compile_definitions(rsec_app_lib PRIVATE RSEC_HAVE_MPI)
endif()

add_executable(rsec main.cpp)
target_link_libraries(rsec PRIVATE rsec_app_lib)
