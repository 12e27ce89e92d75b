# TBB behind core's Executor seam.
add_library(rsec_parallel tbb_executor.cpp)
target_include_directories(rsec_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rsec_parallel PUBLIC rsec_core TBB::tbb)
