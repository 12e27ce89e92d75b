# Files: scenarios (.cfg), meshes (assimp), robots (URDF, SRDF), MoveIt's scenes and requests (yaml-cpp),
# roadmaps (HDF5), reports.
add_library(rsec_io atomic_file.cpp mesh_loader.cpp moveit_yaml.cpp planner_data_archive.cpp read_file.cpp robot_cell.cpp roadmap_h5.cpp
            scenario_file.cpp urdf_robot.cpp warnings.cpp)
add_library(rsec::io ALIAS rsec_io)
set_target_properties(rsec_io PROPERTIES EXPORT_NAME io)
target_include_directories(rsec_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(rsec_io SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_compile_definitions(rsec_io PRIVATE RSEC_VERSION="${PROJECT_VERSION}" RSEC_DATA_DIRS="${RSEC_DATA_DIRS}")
target_link_libraries(rsec_io PUBLIC rsec_core PRIVATE assimp::assimp urdfdom::urdfdom_model ${TINYXML_LIBRARY}
                                             ${YAML_CPP_LIBRARY} ${HDF5_C_LIBRARIES})

# OMPL's roadmap files (ompl/: apps and tests only, neither installed nor
# part of rsec::io, which does not depend on OMPL).
find_package(Boost REQUIRED COMPONENTS graph)  # read_graphml
add_library(rsec_io_ompl ompl/moveit_state_space.cpp ompl/ompl_files.cpp)
target_include_directories(rsec_io_ompl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ompl/include)
target_link_libraries(rsec_io_ompl PUBLIC rsec_io rsec_core_ompl PRIVATE Boost::graph)
