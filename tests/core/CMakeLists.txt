rsec_test_suite(core_tests certificates_test.cpp collision_test.cpp evaluation_test.cpp spanner_test.cpp prm_star_test.cpp roadmap_test.cpp rsec_test.cpp se3_space_test.cpp)
