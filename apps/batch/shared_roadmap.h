#pragma once
// The batch's PRM* roadmaps are built once per run and shared by every
// process writing to the same output directory (shards, MPI ranks). The
// first process that needs one claims it by creating PATH.lock exclusively
// and keeps the claim fresh while it builds; the others wait for the file,
// and take the claim over once it has gone stale (its builder died).
#include <functional>
#include <string>

namespace rsec::app {

// Runs `build`, which must write `path`, unless another process has written
// it or is writing it (then waits for it). Returns whether this process
// built it. A claim untouched for `stale_seconds` is taken over.
bool buildOnce(const std::string& path, const std::function<void()>& build, double stale_seconds);

}  // namespace rsec::app
