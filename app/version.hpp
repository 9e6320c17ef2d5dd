#pragma once
#include <string>

namespace grainwave::cli {
// Version, git commit, compiler, and the versions of the libraries actually linked.
std::string version_text();
}  // namespace grainwave::cli
