// What both pair passes read first of a batch of kWidth slots (dem/contact/lanes.hpp; no include
// guard: compiled once per vector kit, in its namespace, before dem/simd/hertz_mindlin_pass.hpp
// and dem/simd/li_fjaer_pass.hpp).

// The slots kb .. kb + count − 1 of a chunk: the two bodies, their positions and radii, |d|² and
// whether a slot was in contact or now touches.
struct PairBatch {
  int count;
  Mask lanes;
  Index vi, vj, i3, j3;  // i, j and their Vec3 offsets (3 i, 3 j)
  V3 d;                  // x_j − x_i
  Lane dist2, ri, rj, rsum;
  Mask was_active, touching;
};
GW_LANE_INLINE PairBatch load_pair_batch(const PairSlotArrays& a, int kb, int k_end) {
  PairBatch b;
  b.count = k_end - kb < kWidth ? k_end - kb : kWidth;
  b.lanes = first_lanes(b.count);
  b.vi = load_index(b.lanes, a.pair_owner + kb);
  b.vj = load_index(b.lanes, a.pair_j + kb);
  b.i3 = times3(b.vi);
  b.j3 = times3(b.vj);
  b.d = gather3(b.lanes, b.j3, a.position) - gather3(b.lanes, b.i3, a.position);
  b.dist2 = dot(b.d, b.d);
  b.ri = gather(b.lanes, b.vi, a.radius);
  b.rj = gather(b.lanes, b.vj, a.radius);
  b.rsum = b.ri + b.rj;
  b.was_active = load_flags(b.lanes, a.pair_active + kb);
  b.touching = b.lanes & (b.dist2 < b.rsum * b.rsum);
  return b;
}

// The i-side sums of particles [first, last) start at zero.
GW_LANE_INLINE void zero_owner_sums(const PairSlotArrays& a, int first, int last) {
  for (int i = first; i < last; ++i)
    for (int c = 0; c < 3; ++c) a.force[3 * i + c] = a.torque[3 * i + c] = 0.0;
}
