#pragma once
// What the fuzzers feed to rsec's readers. Each returns normally for any
// input, valid or not (a bad one is an InputError, caught); anything else (a
// crash, another exception, a leak, a hang) is a defect. The libFuzzer entry
// points (fuzz_main.cpp) and the corpus regression test (corpus_test.cpp)
// share them.
#include <cstddef>
#include <cstdint>

namespace rsec::fuzz {

// A .cfg text, optionally followed by a line "#mesh" and an OBJ text that the
// .cfg may name as "fuzz.obj"; "box.obj", a valid cube, is there too.
void scenarioInput(const std::uint8_t* data, std::size_t size);

// An HDF5 file image, read as a roadmap file.
void roadmapInput(const std::uint8_t* data, std::size_t size);

}  // namespace rsec::fuzz
