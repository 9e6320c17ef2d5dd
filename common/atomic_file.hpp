#pragma once
// Every result file of grainwave is written atomically: to a temporary file beside the target
// (named with the process id, so two runs never share one), flushed to disk, then renamed over
// the target. A killed run never leaves a half-written file in place of a completed one.
#include <filesystem>
#include <string_view>

namespace grainwave::common {

// Writes `content` to `path` atomically, creating parent folders. Throws std::runtime_error
// naming the path on failure (the temporary file is removed).
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

}  // namespace grainwave::common
