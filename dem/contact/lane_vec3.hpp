// 3-vectors of lanes, in the namespace of the lane kit that includes this file
// (dem/contact/lanes.hpp; no include guard). The orders of the sums are Eigen's for Vector3d (the
// scalar pass's): a · b = (a_x b_x + a_y b_y) + a_z b_z.

struct V3 {
  Lane x, y, z;
};

inline V3 operator+(const V3& a, const V3& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline V3 operator-(const V3& a, const V3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
// s a, componentwise (the same bits as a s)
inline V3 operator*(Lane s, const V3& a) {
  return {s * a.x, s * a.y, s * a.z};
}
inline Lane dot(const V3& a, const V3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline V3 select(Mask m, const V3& yes, const V3& no) {
  return {select(m, yes.x, no.x), select(m, yes.y, no.y), select(m, yes.z, no.z)};
}
// a where m, +0 elsewhere
inline V3 zero_unless(Mask m, const V3& a) {
  const Lane zero = splat(0.0);
  return select(m, a, V3{zero, zero, zero});
}
inline Lane zero_unless(Mask m, Lane a) {
  return select(m, a, splat(0.0));
}
inline V3 zero_vector() {
  const Lane zero = splat(0.0);
  return {zero, zero, zero};
}
