#pragma once
// Results are written atomically: to a temporary file beside the target, flushed, then renamed,
// so a killed run never leaves a half-written file in place of a completed one.
#include <filesystem>
#include <string_view>

namespace grainwave::verification {

// Writes `content` to `path` atomically, creating parent folders. Throws std::runtime_error
// naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace grainwave::verification
