# The rsec command line: no algorithm here, only wiring and printing. One
# library per folder, each needing only those before it:
#   common/  options, progress, JSON records, roadmap generation, the stored-roadmap repair and files around commands
#   view/    `rsec view`'s page
#   batch/   `rsec batch`: plan, runner, job records, tables, plots, MPI (optional)
#   cli/     the other subcommands and main
#   python/  the Python module rsec (RSEC_PYTHON)
add_library(rsec_app_common STATIC common/commands.cpp common/console.cpp common/generation.cpp common/help_formatter.cpp common/json_records.cpp common/state_values.cpp
                                   common/repair.cpp common/roadmap_files.cpp)
target_include_directories(rsec_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rsec_app_common PUBLIC rsec_core rsec_core_ompl rsec_parallel rsec_io rsec_sparsify CLI11::CLI11
                                              nlohmann_json::nlohmann_json)

# The viewer's page is compiled in; three.js is read from Debian's libjs-three when a page is written.
file(READ view/view_template.html RSEC_VIEW_TEMPLATE)
configure_file(view/view_template.cpp.in view_template.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS view/view_template.html)
set(RSEC_THREE_JS "/usr/share/javascript/three/three.min.js" CACHE FILEPATH "three.js that rsec view embeds")
add_library(rsec_view STATIC view/cmd_view.cpp view/view_page.cpp view/view_scene.cpp ${CMAKE_CURRENT_BINARY_DIR}/view_template.cpp)
target_compile_definitions(rsec_view PRIVATE RSEC_THREE_JS="${RSEC_THREE_JS}")
target_link_libraries(rsec_view PUBLIC rsec_app_common)

file(GLOB batch_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/batch/*.cpp)
add_library(rsec_batch STATIC ${batch_sources})
target_link_libraries(rsec_batch PUBLIC rsec_app_common)
if(RSEC_MPI)
  target_link_libraries(rsec_batch PRIVATE MPI::MPI_CXX)
  target_compile_definitions(rsec_batch PRIVATE RSEC_HAVE_MPI)
endif()

add_library(rsec_cli STATIC cli/cmd_bench.cpp cli/cmd_evaluate.cpp cli/cmd_generate.cpp cli/cmd_interop.cpp cli/cmd_plan.cpp cli/cmd_revalidate.cpp
                            cli/cmd_roadmap.cpp cli/cmd_scenario.cpp cli/cmd_sparsify.cpp)
target_link_libraries(rsec_cli PUBLIC rsec_app_common rsec_io_ompl)

# Everything the command line is made of (for the apps' tests).
add_library(rsec_app_lib INTERFACE)
target_link_libraries(rsec_app_lib INTERFACE rsec_cli rsec_batch rsec_view)

add_executable(rsec cli/main.cpp)
target_link_libraries(rsec PRIVATE rsec_app_lib)

if(RSEC_PYTHON)
  pybind11_add_module(rsec_python NO_EXTRAS python/module.cpp)  # no LTO: its serial link warns
  set_target_properties(rsec_python PROPERTIES OUTPUT_NAME rsec LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/python)
  target_link_libraries(rsec_python PRIVATE rsec_app_common)
  # Debian's python3 finds it under /usr/local/lib/python3/dist-packages for the default prefix.
  set(RSEC_PYTHON_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING "Where the Python module is installed")
  install(TARGETS rsec_python LIBRARY DESTINATION ${RSEC_PYTHON_DIR})
endif()
