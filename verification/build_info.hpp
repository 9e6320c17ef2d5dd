#pragma once
// What a results folder records of the build and the machine that made it.
namespace grainwave::verification {

// The git commit the program was built from (with "-dirty" for uncommitted changes), written at
// build time by cmake/WriteGitInfo.cmake.
const char* git_commit();

// The cores this process may run on: its affinity mask (taskset, a cgroup's cpuset), which
// std::thread::hardware_concurrency ignores (it counts the machine's). Defined in suite.cpp.
int available_cores();

}  // namespace grainwave::verification
