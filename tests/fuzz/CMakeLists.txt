# The fuzz inputs, replayed from the committed corpus in every build; with
# RSEC_FUZZ (clang), also the libFuzzer targets that scripts/fuzz.sh runs.
add_library(rsec_fuzz_inputs STATIC fuzz_inputs.cpp)
target_include_directories(rsec_fuzz_inputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rsec_fuzz_inputs PUBLIC rsec_io)

if(RSEC_FUZZ)
  foreach(input scenario roadmap)
    add_executable(fuzz_${input} fuzz_main.cpp)
    target_compile_definitions(fuzz_${input} PRIVATE FUZZ_INPUT=${input}Input)
    target_link_libraries(fuzz_${input} PRIVATE rsec_fuzz_inputs)
    target_link_options(fuzz_${input} PRIVATE -fsanitize=fuzzer)
  endforeach()
else()
  rsec_test_suite(fuzz_corpus_tests corpus_test.cpp)
  target_link_libraries(fuzz_corpus_tests PRIVATE rsec_fuzz_inputs)
  target_compile_definitions(fuzz_corpus_tests PRIVATE RSEC_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
endif()
