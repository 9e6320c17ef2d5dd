#pragma once
// Version of the FFT library the signal module is linked with (queried at run time).
#include <string>

namespace grainwave::signal {
std::string dependency_versions();
}  // namespace grainwave::signal
