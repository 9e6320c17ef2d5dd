// The contact frame's rotation of a stored contact vector, over lanes (dem/contact/lanes.hpp; no
// include guard: compiled once per lane kit). The scalar pass and every vector pass take it from
// here, so they agree bit for bit.
//
// The stored vector f (shear force or bending moment) is projected onto the new contact plane
// (n = d / |d|, inv_dist = 1 / |d|: f · n is taken as (f · d) / |d|, so it does not wait for n),
// turned by `twist` (rad) about n, and rescaled to its old magnitude, so a rigid-body rotation of
// the pair changes no force magnitude. Zero vectors stay as they are.
//
// The rescaling is sqrt(mag2 / g2) with q = g2 / mag2. For a unit n, n × g ⊥ g and |n × g| = |g|,
// so g2 = (mag2 − f_n²)(1 + twist²): q is known without waiting for g. q differs from 1 by O(θ²)
// per step, so 1.5 − q/2 (one Newton step of 1/sqrt q from 1) is exact to O((q − 1)²) ≈ 1e-16;
// far from 1 (a contact plane turned by more than ~1e-4 rad in one step) the root of the q of the
// computed g is taken, and a g that vanished leaves zero.
inline V3 rotate_with_contact(const V3& f, const V3& n, const V3& d, Lane inv_dist, Lane twist) {
  const Lane zero = splat(0.0), one = splat(1.0);
  const Lane mag2 = dot(f, f);
  const Mask loaded = mag2 != zero;
  if (!any(loaded)) return f;
  // The division depends on the stored vector only: it runs while the geometry is computed.
  const Lane inv_mag2 = one / mag2;
  const Lane f_n = dot(f, d) * inv_dist;
  V3 g = f - f_n * n;
  g = g + twist * cross(n, g);
  const Lane q = (one - f_n * f_n * inv_mag2) * (one + twist * twist);
  Lane scale = splat(1.5) - splat(0.5) * q;
  const Mask far = loaded & !(abs(q - one) < splat(1e-8));
  Mask vanished = zero != zero;
  if (any(far)) [[unlikely]] {
    const Lane g2 = dot(g, g);
    vanished = far & !(g2 > zero);
    scale = select(far, one / sqrt(g2 * inv_mag2), scale);
  }
  return select(loaded, select(vanished, zero_vector(), scale * g), f);
}
