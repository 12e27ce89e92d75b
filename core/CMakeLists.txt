# The algorithms and their data, a folder per area (base, space, world,
# robot, motion, graph, prm, contraction, spanner, evaluation,
# revalidation), each with its public headers under include/rsec/core/AREA and its internals under
# AREA/detail (the contraction's queue, speculation window, contractibility
# checker and local shortest paths; the FCL models; the local planner's
# cutoff tuner). Depends on Eigen and FCL only. A file is picked up here
# without a list to edit.
set(core_areas base space world robot motion graph prm contraction spanner evaluation revalidation)
set(core_globs)
foreach(area IN LISTS core_areas)
  list(APPEND core_globs ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/${area}/detail/*.cpp)
endforeach()
file(GLOB core_sources CONFIGURE_DEPENDS ${core_globs})
add_library(rsec_core ${core_sources})
add_library(rsec::core ALIAS rsec_core)
set_target_properties(rsec_core PROPERTIES EXPORT_NAME core)
target_include_directories(rsec_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rsec_core PUBLIC Eigen3::Eigen fcl)
# The mesh traversals (world/detail/mesh_traversals.cpp) are FCL's own, walked
# here, and libfcl's copy runs uninstrumented: instrumented at the
# sanitizers' -O1, their small Eigen products made the collision-heavy ASan
# tests 10-20x slower in one CI run, so sanitizer and fuzz builds compile
# them as libfcl is compiled.
# The distance grid (world/detail/distance_grid.cpp) is rsec's own and stays
# instrumented, but at -O2: its fill is millions of small products (before a
# block asked only its candidate triangles, it made OMPL's RRTConnect on the
# built-in cubicles miss its 30 s under ASan in one CI run).
if(RSEC_SANITIZE OR RSEC_FUZZ)
  set_source_files_properties(world/detail/mesh_traversals.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=all;-O2")
  set_source_files_properties(world/detail/distance_grid.cpp PROPERTIES COMPILE_OPTIONS "-O2")
endif()

# What core does with OMPL (ompl/: its SPARS2, PRMstar and PathSimplifier on an rsec
# scenario, and the state conversion the OMPL interop and the comparisons
# with OMPL use):
# not part of rsec::core; installed for rsec::sparsify (SPARS2).
add_library(rsec_core_ompl ompl/ompl_prm_star.cpp ompl/path_simplifier.cpp ompl/rrt_connect.cpp ompl/spars2.cpp)
set_target_properties(rsec_core_ompl PROPERTIES EXPORT_NAME core_ompl)
target_include_directories(rsec_core_ompl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/ompl/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rsec_core_ompl PUBLIC rsec_core ompl_imported)
