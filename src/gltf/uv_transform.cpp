// glTF-space texture coordinates (uv_transform.h). The decomposition is checked against the
// lookup itself (tests/gltf/uvtransform_test.cpp), on random transforms and on the
// UVTransformTest files.
#include "gltf/uv_transform.h"

#include <cmath>

namespace p3ds {

UvAffine toGltfUvSpace(const UvAffine& m) {
  // F(x) = P·x + e, F⁻¹ = F. A_g = P·A·P flips the signs of the off-diagonal terms;
  // b_g = P·(A·e + b) + e with A·e = (b, d).
  UvAffine g;
  g.a = m.a;
  g.b = -m.b;
  g.c = -m.c;
  g.d = m.d;
  g.tx = m.b + m.tx;
  g.ty = -(m.d + m.ty) + 1.0;
  return g;
}

std::optional<KhrTextureTransform> khrTextureTransform(const TextureMap& map) {
  const UvAffine g = toGltfUvSpace(uvAffine(map));
  // A_g = Rot_g(r)·diag(s1, s2), Rot_g(r) = [[cos r, sin r], [−sin r, cos r]]:
  // column 1 = s1·(cos r, −sin r), column 2 = s2·(sin r, cos r) — the columns must be orthogonal.
  const double n1 = std::hypot(g.a, g.c), n2 = std::hypot(g.b, g.d);
  if (!(n1 > 0.0) || !(n2 > 0.0)) return std::nullopt;
  const double cosang = (g.a * g.b + g.c * g.d) / (n1 * n2);
  if (std::abs(cosang) > 1e-6) return std::nullopt;
  const double r = std::atan2(-g.c, g.a);  // s1 = n1 > 0
  const double s2 = g.b * std::sin(r) + g.d * std::cos(r);
  KhrTextureTransform k;
  k.offset = {static_cast<float>(g.tx), static_cast<float>(g.ty)};
  k.rotation = static_cast<float>(r);
  k.scale = {static_cast<float>(n1), static_cast<float>(s2)};
  return k;
}

}  // namespace p3ds
