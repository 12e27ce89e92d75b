# Files: scenarios (.cfg), meshes (assimp), roadmaps (HDF5), reports.
add_library(rsec_io atomic_file.cpp mesh_loader.cpp roadmap_h5.cpp scenario_file.cpp)
target_include_directories(rsec_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(rsec_io SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(rsec_io PUBLIC rsec_core PRIVATE assimp::assimp ${HDF5_C_LIBRARIES})
