rsec_test_suite(parallel_tests LINK rsec_parallel rsec_io SOURCES answers_test.cpp determinism_test.cpp)
