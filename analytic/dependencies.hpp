#pragma once
// Versions of the libraries the reference models are linked with (queried at run time).
#include <string>

namespace grainwave::analytic {
std::string dependency_versions();
}  // namespace grainwave::analytic
