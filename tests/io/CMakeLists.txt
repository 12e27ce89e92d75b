rsec_test_suite(io_tests LINK rsec_io rsec_io_ompl SOURCES builtin_scenarios_test.cpp mesh_loader_test.cpp
                ompl_import_test.cpp planner_data_archive_test.cpp roadmap_h5_test.cpp scenario_file_test.cpp
                moveit_archive_test.cpp moveit_yaml_test.cpp urdf_robot_test.cpp)
target_include_directories(io_tests SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(io_tests PRIVATE ${HDF5_C_LIBRARIES})
target_compile_definitions(io_tests PRIVATE RSEC_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
