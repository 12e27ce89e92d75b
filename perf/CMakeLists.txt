# Google Benchmark suites: speed targets live here, never in timed unit tests.
find_package(benchmark REQUIRED)
foreach(bench prm_bench rsec_bench)
  add_executable(${bench} ${bench}.cpp)
  target_include_directories(${bench} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${bench} PRIVATE benchmark::benchmark rsec_core_ompl rsec_parallel rsec_io)
endforeach()

# What a robot state costs: kinematics, validity, clearance (the Panda before its shelf).
add_executable(robot_bench robot_bench.cpp)
target_link_libraries(robot_bench PRIVATE benchmark::benchmark rsec_io)

# Queries per second: rsec's querier against OMPL's PRM seeded with the same roadmap.
add_executable(plan_bench plan_bench.cpp)
target_link_libraries(plan_bench PRIVATE benchmark::benchmark rsec_core_ompl rsec_io_ompl)

# Side by side with OMPL's own PRMstar: its timed phases against rsec's by checks.
add_executable(ompl_roadmaps ompl_roadmaps.cpp)
target_link_libraries(ompl_roadmaps PRIVATE rsec_core_ompl rsec_io)

# A roadmap in a changed scene: revalidated, planned in lazily, or built afresh.
add_executable(changed_scene changed_scene.cpp)
target_link_libraries(changed_scene PRIVATE rsec_parallel rsec_io)

# A problem set's starts and goals picked in each problem's scene, the goals near obstacles.
add_executable(problem_ends problem_ends.cpp)
target_link_libraries(problem_ends PRIVATE rsec_io)

# How far a per-link certificate could reach on a robot, at best (actual link displacements).
add_executable(link_coverage link_coverage.cpp)
target_link_libraries(link_coverage PRIVATE rsec_io)
