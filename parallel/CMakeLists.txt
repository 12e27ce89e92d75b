# TBB behind core's Executor seam.
add_library(rsec_parallel tbb_executor.cpp)
add_library(rsec::parallel ALIAS rsec_parallel)
set_target_properties(rsec_parallel PROPERTIES EXPORT_NAME parallel)
target_include_directories(rsec_parallel PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rsec_parallel PUBLIC rsec_core TBB::tbb)
