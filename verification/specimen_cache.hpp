#pragma once
// Finished specimens cached on disk, keyed by the hash of everything that made them (the
// canonical genesis description of CaseSpec, which includes the generator version), so that a
// suite generates each specimen once.
//
//   CACHE/<16 hex digits>/specimen.txt   x y z r per sphere (%.17g: bitwise round trip), with the
//                                        box in the header comment
//   CACHE/<16 hex digits>/genesis.json   the description (checked on load), the statistics and
//                                        the checksum of specimen.txt (`spheres_fnv1a`)
// Files are written atomically; an entry whose description differs from the request (a hash
// collision), whose spheres do not match their checksum (an edited or damaged entry) or that fails
// to parse is not used, and cached_specimen() regenerates it and says why.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "lab/genesis.hpp"

namespace grainwave::verification {

std::filesystem::path specimen_cache_entry(const std::filesystem::path& cache, std::uint64_t hash);

// nullopt if there is no usable entry; `why` (if given) then says what was wrong with one that
// exists (empty when there is none).
std::optional<lab::Specimen> load_cached_specimen(const std::filesystem::path& cache,
                                                  std::uint64_t hash,
                                                  const std::string& description,
                                                  std::string* why = nullptr);

void store_cached_specimen(const std::filesystem::path& cache, std::uint64_t hash,
                           const std::string& description, const lab::Specimen& specimen);

// The cached specimen, or a freshly generated one (then stored). `generated` tells which; an
// entry that was there but not usable is reported through `announce` before it is replaced.
lab::Specimen cached_specimen(const std::filesystem::path& cache, std::uint64_t hash,
                              const std::string& description, const lab::GenesisParams& params,
                              bool* generated = nullptr,
                              const std::function<void(const std::string&)>& announce = {});

}  // namespace grainwave::verification
