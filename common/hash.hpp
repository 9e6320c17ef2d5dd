#pragma once
// FNV-1a, 64 bits: the one byte hash of grainwave (checksums of checkpoints and cached specimens,
// the keys of cached specimens, checkpoints and resumed suite cases, the bench's motion hash).
// Not cryptographic: it tells changed data from unchanged, not tampered data from honest.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace grainwave::common {

// The standard FNV-1a 64 offset basis and prime.
inline constexpr std::uint64_t kFnv1aBasis = 0xcbf29ce484222325ull;
inline constexpr std::uint64_t kFnv1aPrime = 0x100000001b3ull;
// The basis of every hash grainwave stores or compares with a stored one: the standard basis
// 14695981039346656037 with its last decimal digit lost (1469598103934665603), as the first
// checkpoints were written. Checkpoint checksums, specimen-cache checksums and keys, checkpoint
// identities and resumed suite cases hold hashes from this basis, so it stays: a hash of either
// basis is as good as the other at telling changed data from unchanged.
inline constexpr std::uint64_t kStoredHashBasis = 1469598103934665603ull;

// The hash of the bytes from the standard basis.
std::uint64_t fnv1a(const void* data, std::size_t size);
std::uint64_t fnv1a(std::string_view text);
// The hash from `basis`: kStoredHashBasis, or the hash of the bytes before, so that bytes hashed
// in pieces give the hash of their concatenation. (The basis comes first: as a defaulted last
// argument, fnv1a("text", basis) would take the basis for a size.)
std::uint64_t fnv1a(std::uint64_t basis, const void* data, std::size_t size);
std::uint64_t fnv1a(std::uint64_t basis, std::string_view text);

}  // namespace grainwave::common
