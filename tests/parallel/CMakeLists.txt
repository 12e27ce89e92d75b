rsec_test_suite(parallel_tests LINK rsec_parallel rsec_io rsec_core_ompl SOURCES answers_test.cpp changed_scene_test.cpp determinism_test.cpp
                robot_roadmap_test.cpp)
