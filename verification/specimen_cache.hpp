#pragma once
// Finished specimens cached on disk, keyed by the hash of everything that made them (the
// canonical genesis description of CaseSpec, which includes the generator version), so that a
// suite generates each specimen once.
//
//   CACHE/<16 hex digits>/specimen.txt   x y z r per sphere (%.17g: bitwise round trip), with the
//                                        box in the header comment
//   CACHE/<16 hex digits>/genesis.json   the description (checked on load) and the statistics
// Files are written atomically; an entry whose description differs from the request (a hash
// collision) or that fails to parse is regenerated.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "dem/genesis.hpp"

namespace grainwave::verification {

std::filesystem::path specimen_cache_entry(const std::filesystem::path& cache, std::uint64_t hash);

std::optional<dem::Specimen> load_cached_specimen(const std::filesystem::path& cache,
                                                  std::uint64_t hash,
                                                  const std::string& description);

void store_cached_specimen(const std::filesystem::path& cache, std::uint64_t hash,
                           const std::string& description, const dem::Specimen& specimen);

// The cached specimen, or a freshly generated one (then stored). `generated` tells which.
dem::Specimen cached_specimen(const std::filesystem::path& cache, std::uint64_t hash,
                              const std::string& description, const dem::GenesisParams& params,
                              bool* generated = nullptr);

}  // namespace grainwave::verification
