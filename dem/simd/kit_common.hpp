// The part of a vector lane kit written in its own primitives, the same in every kit
// (dem/contact/lanes.hpp; no include guard: included at the end of dem/simd/kit_avx2.hpp and
// dem/simd/kit_avx512.hpp, in their namespaces).

// std::min(a, b) = b < a ? b : a and std::max(a, b) = a < b ? b : a, zero signs included
GW_LANE_INLINE Lane min(Lane a, Lane b) {
  return select(b < a, b, a);
}
GW_LANE_INLINE Lane max(Lane a, Lane b) {
  return select(a < b, b, a);
}
// Element idx3 / 3 of an array of 3-vectors (idx3 = 3 idx); lanes outside m read nothing (0).
GW_LANE_INLINE V3 gather3(Mask m, Index idx3, const double* base) {
  return {gather(m, idx3, base), gather(m, idx3, base + 1), gather(m, idx3, base + 2)};
}
GW_LANE_INLINE void spill(const V3& a, double (&out)[3][kWidth]) {
  spill(a.x, out[0]);
  spill(a.y, out[1]);
  spill(a.z, out[2]);
}
GW_LANE_INLINE void prefetch(const void* p) {
  _mm_prefetch(static_cast<const char*>(p), _MM_HINT_T0);
}
