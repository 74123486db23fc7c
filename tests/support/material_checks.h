#pragma once
// Two canonical materials compared field by field, each difference a failure of its own (the
// round trips through extras.phong and the JSON schema must give back every field exactly).
#include <gtest/gtest.h>

#include "model/material.h"

namespace p3ds::checks {

inline void expectSameMaterial(const Material& a, const Material& b) {
  SCOPED_TRACE("material '" + a.name + "'");
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.shader, b.shader);
  EXPECT_EQ(a.ambient, b.ambient);
  EXPECT_EQ(a.diffuse, b.diffuse);
  EXPECT_EQ(a.specular, b.specular);
  EXPECT_EQ(a.specular_level, b.specular_level);
  EXPECT_EQ(a.glossiness, b.glossiness);
  EXPECT_EQ(a.exponent_override, b.exponent_override);
  EXPECT_EQ(a.soften, b.soften);
  EXPECT_EQ(a.k_mode, b.k_mode);
  EXPECT_EQ(a.k, b.k);
  EXPECT_EQ(a.self_illum, b.self_illum);
  EXPECT_EQ(a.self_illum_color, b.self_illum_color);
  EXPECT_EQ(a.opacity, b.opacity);
  EXPECT_EQ(a.two_sided, b.two_sided);
  EXPECT_EQ(a.faceted, b.faceted);
  EXPECT_EQ(a.wire, b.wire);
  for (size_t c = 0; c < kMapChannelCount; ++c) {
    SCOPED_TRACE(mapChannelName(static_cast<MapChannel>(c)));
    ASSERT_EQ(a.maps[c].has_value(), b.maps[c].has_value());
    if (!a.maps[c]) continue;
    const TextureMap &x = *a.maps[c], &y = *b.maps[c];
    EXPECT_EQ(x.file, y.file);
    EXPECT_EQ(x.amount, y.amount);
    EXPECT_EQ(x.uv_scale, y.uv_scale);
    EXPECT_EQ(x.uv_offset, y.uv_offset);
    EXPECT_EQ(x.uv_rotation_deg, y.uv_rotation_deg);
    EXPECT_EQ(x.tiling, y.tiling);
    EXPECT_EQ(x.blur, y.blur);
    EXPECT_EQ(x.invert, y.invert);
    EXPECT_EQ(x.alpha_source, y.alpha_source);
  }
}

}  // namespace p3ds::checks
