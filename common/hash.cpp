#include "common/hash.hpp"

namespace grainwave::common {

std::uint64_t fnv1a(std::uint64_t basis, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::uint64_t h = basis;
  for (std::size_t i = 0; i < size; ++i) h = (h ^ bytes[i]) * kFnv1aPrime;
  return h;
}

std::uint64_t fnv1a(std::uint64_t basis, std::string_view text) {
  return fnv1a(basis, text.data(), text.size());
}

std::uint64_t fnv1a(const void* data, std::size_t size) {
  return fnv1a(kFnv1aBasis, data, size);
}

std::uint64_t fnv1a(std::string_view text) {
  return fnv1a(kFnv1aBasis, text.data(), text.size());
}

}  // namespace grainwave::common
