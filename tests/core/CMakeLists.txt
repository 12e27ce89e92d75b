rsec_test_suite(core_tests LINK rsec_core rsec_core_ompl SOURCES certificates_test.cpp collision_test.cpp contractibility_test.cpp edge_queue_test.cpp evaluation_test.cpp greedy_spanner_test.cpp
                ompl_prm_star_test.cpp spanner_test.cpp prm_star_test.cpp relaxed_and_guarded_test.cpp roadmap_test.cpp stretch_repair_test.cpp rsec_settings_test.cpp rsec_test.cpp path_search_test.cpp se3_space_test.cpp
                joint_space_test.cpp robot_model_test.cpp shape_test.cpp edge_order_test.cpp speculation_window_test.cpp)
