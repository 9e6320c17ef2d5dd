#pragma once
// What every command that runs cases does with its input file and its results folder: read the
// file with bad input as a UsageError (exit 2), and hold the folder for this process.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "app/command.hpp"
#include "verification/config.hpp"
#include "verification/folder_lock.hpp"

namespace grainwave::cli {

// read(file); its ConfigError (which names file, line and key) and its std::invalid_argument
// (prefixed with the file) become UsageErrors.
template <class Read>
auto read_input(const std::string& file, Read read) -> decltype(read(file)) {
  try {
    return read(file);
  } catch (const verification::ConfigError& e) {
    throw UsageError(e.what());
  } catch (const std::invalid_argument& e) {
    throw UsageError(file + ": " + e.what());
  }
}

// Holds `folder` (created if needed) in `lock` until the lock goes; a folder another process
// holds is a UsageError.
inline void lock_results_folder(std::optional<verification::FolderLock>& lock,
                                const std::filesystem::path& folder) {
  try {
    lock.emplace(folder);
  } catch (const verification::FolderInUse& e) {
    throw UsageError(e.what());
  }
}

}  // namespace grainwave::cli
