# The algorithms and their data. Depends on Eigen and FCL only (OMPL is used
# by the tests that compare semantics with it). detail/ holds RSEC's
# internals: its queue, speculation window, contractibility checker and the
# local shortest paths of the relaxed method and the stretch guard.
add_library(rsec_core
  attempt_profile.cpp certificates.cpp collision_world.cpp evaluation.cpp executor.cpp local_planner.cpp mesh.cpp
  nearest.cpp path_search.cpp prm_star.cpp roadmap.cpp roadmap_check.cpp rsec.cpp rsec_settings.cpp se3_space.cpp
  spanner.cpp
  detail/contractibility.cpp detail/edge_queue.cpp detail/local_paths.cpp detail/speculation_window.cpp)
add_library(rsec::core ALIAS rsec_core)
set_target_properties(rsec_core PROPERTIES EXPORT_NAME core)
target_include_directories(rsec_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rsec_core PUBLIC Eigen3::Eigen fcl)

# OMPL's SPARS2 on an rsec scenario (the baseline): apps and tests only, so
# that the installed rsec::core does not depend on OMPL.
add_library(rsec_core_ompl spars2.cpp)
target_link_libraries(rsec_core_ompl PUBLIC rsec_core PRIVATE ompl_imported)
