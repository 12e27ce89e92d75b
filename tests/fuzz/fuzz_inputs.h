#pragma once
// What the fuzzers feed to rsec's readers. Each returns for any input,
// true when it read, false when it was refused with an InputError; anything else (a
// crash, another exception, a leak, a hang) is a defect. The libFuzzer entry
// points (fuzz_main.cpp) and the corpus regression test (corpus_test.cpp)
// share them.
#include <cstddef>
#include <cstdint>
#include <string>

namespace rsec::fuzz {

// A .cfg text, optionally followed by a line "#mesh" and an OBJ text that the
// .cfg may name as "fuzz.obj"; "box.obj", a valid cube, is there too.
bool scenarioInput(const std::uint8_t* data, std::size_t size);

// A roadmap file's content as records (see RoadmapRecords in
// fuzz_inputs.cpp): attributes and datasets of any name, type, shape and
// value, written into an HDF5 file image that is then read as a roadmap.
// Structure, not raw bytes: what rsec's reader must survive is any content
// an HDF5 file can hold; HDF5's own parser of corrupt bytes is the library's
// concern (fuzzed by OSS-Fuzz, and leaking or allocating wildly on such
// input in Debian 12's 1.10.8, so it would only make this target flaky).
bool roadmapInput(const std::uint8_t* data, std::size_t size);

// The records that roadmapInput turns back into `file`: how the seed corpus
// is made (make_roadmap_seeds).
std::string recordsOfRoadmapFile(const std::string& file);

// An HDF5 roadmap file read from memory, as roadmapInput reads its image
// (the corpus regression test replays committed .h5 files through it).
bool roadmapImageInput(const std::uint8_t* data, std::size_t size);

// An OMPL PlannerDataStorage archive, and a GraphML text, imported for the
// built-in easy scenario as `rsec import --drop-invalid` does. What an
// import accepts is stored, read back by rsec's reader and checked: a
// refusal there, or a problem `rsec roadmap check` would report, aborts.
bool archiveInput(const std::uint8_t* data, std::size_t size);
bool graphmlInput(const std::uint8_t* data, std::size_t size);

// A MoveIt PlanningScene, and a MotionPlanRequest, as YAML text.
bool sceneInput(const std::uint8_t* data, std::size_t size);
bool requestInput(const std::uint8_t* data, std::size_t size);

}  // namespace rsec::fuzz
