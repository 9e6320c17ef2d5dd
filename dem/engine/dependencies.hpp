#pragma once
// Versions of the libraries the engine is built against (for `grainwave --version`).
#include <string>

namespace grainwave::dem {
std::string dependency_versions();
}  // namespace grainwave::dem
