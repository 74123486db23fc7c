// Material chunks, field by field, on fixtures built byte by byte (docs/FORMAT_3DS.md §4).
#include "import/material.h"

#include <cmath>

#include "fixtures.h"

namespace p3ds::test {
namespace {

using w3ds::ChunkWriter;

TEST(ReaderColor, Color24ThenLinColor24GivesLinear) {
  raw::Material m = readOneMaterial(oneMaterial([](ChunkWriter& w) {
    w.open(chunk::MAT_DIFFUSE);
    w.color24({10, 20, 30});
    w.color24({40, 50, 60}, true);
    w.close();
  }));
  ASSERT_TRUE(m.diffuse);
  EXPECT_EQ(m.diffuse->color_24, (raw::Rgb8{10, 20, 30}));
  EXPECT_EQ(m.diffuse->lin_color_24, (raw::Rgb8{40, 50, 60}));
  auto c = resolvedColor(*m.diffuse);
  ASSERT_TRUE(c);
  EXPECT_FLOAT_EQ((*c)[0], 40.0f / 255.0f);
  EXPECT_FLOAT_EQ((*c)[1], 50.0f / 255.0f);
  EXPECT_FLOAT_EQ((*c)[2], 60.0f / 255.0f);
}

TEST(ReaderColor, LinColor24ThenColor24StillGivesLinear) {
  raw::Material m = readOneMaterial(oneMaterial([](ChunkWriter& w) {
    w.open(chunk::MAT_DIFFUSE);
    w.color24({40, 50, 60}, true);
    w.color24({10, 20, 30});
    w.close();
  }));
  ASSERT_TRUE(m.diffuse);
  auto c = resolvedColor(*m.diffuse);
  ASSERT_TRUE(c);
  EXPECT_FLOAT_EQ((*c)[0], 40.0f / 255.0f);
  EXPECT_FLOAT_EQ((*c)[2], 60.0f / 255.0f);
}

TEST(ReaderColor, FloatKindsAndPrecedence) {
  raw::Material m = readOneMaterial(oneMaterial([](ChunkWriter& w) {
    w.open(chunk::MAT_SPECULAR);
    w.colorF({0.5f, 0.25f, 0.125f}, true);
    w.colorF({0.9f, 0.8f, 0.7f});
    w.color24({1, 2, 3});
    w.close();
  }));
  ASSERT_TRUE(m.specular);
  EXPECT_EQ(m.specular->color_f, (raw::RgbF{0.9f, 0.8f, 0.7f}));
  EXPECT_EQ(m.specular->lin_color_f, (raw::RgbF{0.5f, 0.25f, 0.125f}));
  EXPECT_EQ(resolvedColor(*m.specular), (raw::RgbF{0.5f, 0.25f, 0.125f}));
}

// lib3ds ignores FLOAT_PERCENTAGE (docs/FORMAT_3DS.md §4): ours reads it as a fraction.
TEST(ReaderPercent, FloatPercentageIsAFraction) {
  raw::Material m = readOneMaterial(oneMaterial([](ChunkWriter& w) {
    w.floatPercent(chunk::MAT_TRANSPARENCY, 0.25f);
    w.floatPercent(chunk::MAT_SHININESS, 0.4f);
  }));
  ASSERT_TRUE(m.transparency);
  EXPECT_EQ(m.transparency->kind, raw::Percent::Kind::Float);
  EXPECT_FLOAT_EQ(m.transparency->float_value, 0.25f);
  EXPECT_DOUBLE_EQ(m.transparency->fraction(), 0.25);
  ASSERT_TRUE(m.shininess);
  EXPECT_NEAR(m.shininess->fraction(), 0.4, 1e-7);
}

TEST(ReaderPercent, IntPercentage) {
  raw::Material m =
      readOneMaterial(oneMaterial([](ChunkWriter& w) { w.intPercent(chunk::MAT_SHIN2PCT, 30); }));
  ASSERT_TRUE(m.shin2pct);
  EXPECT_EQ(m.shin2pct->kind, raw::Percent::Kind::Int);
  EXPECT_EQ(m.shin2pct->int_value, 30);
  EXPECT_DOUBLE_EQ(m.shin2pct->fraction(), 0.30);
}

// Assimp drops every payload-less chunk, so it never sees two-sided (§2.2).
TEST(ReaderFlags, EveryFlagChunkOfLength6IsSet) {
  struct F {
    uint16_t id;
    bool raw::Material::*field;
  };
  const F flags[] = {{chunk::MAT_SELF_ILLUM, &raw::Material::self_illum},
                     {chunk::MAT_TWO_SIDE, &raw::Material::two_side},
                     {chunk::MAT_DECAL, &raw::Material::decal},
                     {chunk::MAT_ADDITIVE, &raw::Material::additive},
                     {chunk::MAT_WIRE, &raw::Material::wire},
                     {chunk::MAT_SUPERSMP, &raw::Material::supersample},
                     {chunk::MAT_FACEMAP, &raw::Material::facemap},
                     {chunk::MAT_XPFALLIN, &raw::Material::xpfallin},
                     {chunk::MAT_PHONGSOFT, &raw::Material::phongsoft},
                     {chunk::MAT_WIREABS, &raw::Material::wireabs},
                     {chunk::MAT_USE_XPFALL, &raw::Material::use_xpfall},
                     {chunk::MAT_USE_REFBLUR, &raw::Material::use_refblur}};
  for (const F& f : flags) {
    auto bytes = oneMaterial([&](ChunkWriter& w) { w.flag(f.id); });
    // The flag chunk is the last 6 bytes: id, length 6.
    ASSERT_EQ(bytes[bytes.size() - 4], 6);
    raw::Material m = readOneMaterial(bytes);
    for (const F& g : flags)
      EXPECT_EQ(m.*(g.field), g.id == f.id) << chunkName(f.id) << " / " << chunkName(g.id);
  }
}

TEST(ReaderMaterial, EveryScalarField) {
  raw::Material m = readOneMaterial(oneMaterial([](ChunkWriter& w) {
    w.stringChunk(chunk::MAT_NAME, "Green Phong");
    w.open(chunk::MAT_AMBIENT);
    w.color24({25, 140, 25});
    w.close();
    w.open(chunk::MAT_DIFFUSE);
    w.colorF({0.1f, 0.55f, 0.1f});
    w.close();
    w.open(chunk::MAT_SPECULAR);
    w.color24({229, 229, 229});
    w.close();
    w.intPercent(chunk::MAT_SHININESS, 30);
    w.intPercent(chunk::MAT_SHIN2PCT, 100);
    w.intPercent(chunk::MAT_SHIN3PCT, 7);
    w.intPercent(chunk::MAT_TRANSPARENCY, 20);
    w.floatPercent(chunk::MAT_XPFALL, 0.5f);
    w.intPercent(chunk::MAT_REFBLUR, 12);
    w.intPercent(chunk::MAT_SELF_ILPCT, 40);
    w.floatChunk(chunk::MAT_WIRESIZE, 2.5f);
    w.i16Chunk(chunk::MAT_SHADING, 3);
    w.open(chunk::MAT_ACUBIC);
    w.u8(1), w.u8(2), w.i16(0x9), w.i32(256), w.i32(5);
    w.close();
  }));
  EXPECT_EQ(m.name, "Green Phong");
  EXPECT_EQ(m.ambient->color_24, (raw::Rgb8{25, 140, 25}));
  EXPECT_EQ(m.diffuse->color_f, (raw::RgbF{0.1f, 0.55f, 0.1f}));
  EXPECT_EQ(m.specular->color_24, (raw::Rgb8{229, 229, 229}));
  EXPECT_EQ(m.shininess->int_value, 30);
  EXPECT_EQ(m.shin2pct->int_value, 100);
  EXPECT_EQ(m.shin3pct->int_value, 7);
  EXPECT_EQ(m.transparency->int_value, 20);
  EXPECT_EQ(m.xpfall->kind, raw::Percent::Kind::Float);
  EXPECT_FLOAT_EQ(m.xpfall->float_value, 0.5f);
  EXPECT_EQ(m.refblur->int_value, 12);
  EXPECT_EQ(m.self_ilpct->int_value, 40);
  EXPECT_EQ(m.wire_size, 2.5f);
  EXPECT_EQ(m.shading, 3);
  ASSERT_TRUE(m.acubic);
  EXPECT_EQ(m.acubic->shade, 1);
  EXPECT_EQ(m.acubic->antialias, 2);
  EXPECT_EQ(m.acubic->flags, 9);
  EXPECT_EQ(m.acubic->map_size, 256);
  EXPECT_EQ(m.acubic->nth_frame, 5);
  for (size_t i = 0; i < raw::kMapSlotCount; ++i) EXPECT_FALSE(m.maps[i] || m.masks[i]);
  EXPECT_FALSE(m.two_side);
}

TEST(ReaderMaterial, AbsentFieldsStayAbsent) {
  raw::Material m =
      readOneMaterial(oneMaterial([](ChunkWriter& w) { w.stringChunk(chunk::MAT_NAME, "bare"); }));
  EXPECT_EQ(m.name, "bare");
  EXPECT_FALSE(m.ambient || m.diffuse || m.specular || m.shininess || m.shin2pct || m.shin3pct ||
               m.transparency);
  EXPECT_FALSE(m.xpfall || m.refblur || m.self_ilpct || m.wire_size || m.shading || m.acubic);
}

// All 8 maps and 8 masks, each with every sub-chunk and values that differ per slot.
TEST(ReaderMaps, EveryChannelAndMaskWithEverySubChunk) {
  auto writeBlock = [](ChunkWriter& w, uint16_t id, int k) {
    w.open(id);
    w.i16Chunk(chunk::INT_PERCENTAGE, static_cast<int16_t>(10 + k));
    w.stringChunk(chunk::MAT_MAPNAME, "MAP" + std::to_string(k) + ".PNG");
    w.u16Chunk(chunk::MAT_MAP_TILING, static_cast<uint16_t>(0x2 | (k << 4)));
    w.floatChunk(chunk::MAT_MAP_TEXBLUR, 0.07f + 0.01f * static_cast<float>(k));
    w.floatChunk(chunk::MAT_MAP_USCALE, 2.0f + static_cast<float>(k));
    w.floatChunk(chunk::MAT_MAP_VSCALE, 3.0f + static_cast<float>(k));
    w.floatChunk(chunk::MAT_MAP_UOFFSET, 0.25f * static_cast<float>(k));
    w.floatChunk(chunk::MAT_MAP_VOFFSET, -0.5f * static_cast<float>(k));
    w.floatChunk(chunk::MAT_MAP_ANG, 30.0f + static_cast<float>(k));
    const auto b = static_cast<uint8_t>(k);
    w.rgb8Chunk(chunk::MAT_MAP_COL1, {b, 1, 2});
    w.rgb8Chunk(chunk::MAT_MAP_COL2, {b, 3, 4});
    w.rgb8Chunk(chunk::MAT_MAP_RCOL, {b, 5, 6});
    w.rgb8Chunk(chunk::MAT_MAP_GCOL, {b, 7, 8});
    w.rgb8Chunk(chunk::MAT_MAP_BCOL, {b, 9, 10});
    w.i16Chunk(chunk::MAT_BUMP_PERCENT, static_cast<int16_t>(100 + k));
    w.close();
  };
  const uint16_t maps[8] = {chunk::MAT_TEXMAP,  chunk::MAT_TEX2MAP, chunk::MAT_OPACMAP,  chunk::MAT_BUMPMAP,
                            chunk::MAT_SPECMAP, chunk::MAT_SHINMAP, chunk::MAT_SELFIMAP, chunk::MAT_REFLMAP};
  const uint16_t masks[8] = {chunk::MAT_TEXMASK,   chunk::MAT_TEX2MASK, chunk::MAT_OPACMASK,
                             chunk::MAT_BUMPMASK,  chunk::MAT_SPECMASK, chunk::MAT_SHINMASK,
                             chunk::MAT_SELFIMASK, chunk::MAT_REFLMASK};
  raw::Material m = readOneMaterial(oneMaterial([&](ChunkWriter& w) {
    for (int i = 0; i < 8; ++i) {
      writeBlock(w, maps[i], i);
      writeBlock(w, masks[i], 20 + i);
    }
  }));
  for (int i = 0; i < 8; ++i) {
    for (int which = 0; which < 2; ++which) {
      const int k = which ? 20 + i : i;
      const auto& ob = which ? m.masks[static_cast<size_t>(i)] : m.maps[static_cast<size_t>(i)];
      ASSERT_TRUE(ob) << i << " " << which;
      const raw::MapBlock& b = *ob;
      const auto fk = static_cast<float>(k);
      EXPECT_EQ(b.chunk_id, which ? masks[i] : maps[i]);
      EXPECT_EQ(b.amount->kind, raw::Percent::Kind::Int);
      EXPECT_EQ(b.amount->int_value, 10 + k);
      EXPECT_EQ(b.file, "MAP" + std::to_string(k) + ".PNG");
      EXPECT_EQ(b.tiling, 0x2 | (k << 4));
      EXPECT_FALSE(b.tiling_old);
      EXPECT_FLOAT_EQ(*b.blur, 0.07f + 0.01f * fk);
      EXPECT_FALSE(b.blur_old);
      EXPECT_EQ(b.u_scale, 2.0f + fk);
      EXPECT_EQ(b.v_scale, 3.0f + fk);
      EXPECT_EQ(b.u_offset, 0.25f * fk);
      EXPECT_EQ(b.v_offset, -0.5f * fk);
      EXPECT_EQ(b.rotation_deg, 30.0f + fk);
      const auto kb = static_cast<uint8_t>(k);
      EXPECT_EQ(b.col1, (raw::Rgb8{kb, 1, 2}));
      EXPECT_EQ(b.col2, (raw::Rgb8{kb, 3, 4}));
      EXPECT_EQ(b.rcol, (raw::Rgb8{kb, 5, 6}));
      EXPECT_EQ(b.gcol, (raw::Rgb8{kb, 7, 8}));
      EXPECT_EQ(b.bcol, (raw::Rgb8{kb, 9, 10}));
      EXPECT_EQ(b.bump_percent, 100 + k);
    }
  }
  EXPECT_EQ(m.map(raw::MapSlot::Bump)->chunk_id, chunk::MAT_BUMPMAP);
  EXPECT_EQ(m.mask(raw::MapSlot::Shininess)->chunk_id, chunk::MAT_SHINMASK);
}

TEST(ReaderMaps, OldTilingOldBlurAndFloatAmount) {
  raw::Material m = readOneMaterial(oneMaterial([](ChunkWriter& w) {
    w.open(chunk::MAT_TEXMAP);
    w.floatChunk(chunk::FLOAT_PERCENTAGE, 0.5f);
    w.stringChunk(chunk::MAT_MAPNAME, "OLD.GIF");
    w.u16Chunk(chunk::MAT_MAP_TILINGOLD, 0x11);
    w.floatChunk(chunk::MAT_MAP_TEXBLUR_OLD, 3.0f);
    w.close();
  }));
  const auto& t = m.map(raw::MapSlot::Texture1);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->amount->kind, raw::Percent::Kind::Float);
  EXPECT_DOUBLE_EQ(t->amount->fraction(), 0.5);
  EXPECT_EQ(t->tiling_old, 0x11);
  EXPECT_FALSE(t->tiling);
  EXPECT_EQ(t->blur_old, 3.0f);
  EXPECT_FALSE(t->blur);
}

// The "XD Soft" exporter writes MAT_MAP_UOFFSET twice (§4.1): the last one wins.
TEST(ReaderMaterial, RepeatedChunkLastWins) {
  raw::Material m = readOneMaterial(oneMaterial([](ChunkWriter& w) {
    w.open(chunk::MAT_DIFFUSE);
    w.color24({1, 1, 1});
    w.close();
    w.open(chunk::MAT_DIFFUSE);
    w.color24({9, 8, 7});
    w.close();
    w.intPercent(chunk::MAT_SHININESS, 10);
    w.floatPercent(chunk::MAT_SHININESS, 0.75f);
    w.open(chunk::MAT_TEXMAP);
    w.floatChunk(chunk::MAT_MAP_UOFFSET, 0.1f);
    w.floatChunk(chunk::MAT_MAP_UOFFSET, 0.6f);
    w.close();
    w.stringChunk(chunk::MAT_NAME, "first");
    w.stringChunk(chunk::MAT_NAME, "second");
  }));
  EXPECT_EQ(m.diffuse->color_24, (raw::Rgb8{9, 8, 7}));
  EXPECT_EQ(m.shininess->kind, raw::Percent::Kind::Float);
  EXPECT_FLOAT_EQ(m.shininess->float_value, 0.75f);
  EXPECT_EQ(m.map(raw::MapSlot::Texture1)->u_offset, 0.6f);
  EXPECT_EQ(m.name, "second");
}

// three.js lets MAT_AMBIENT overwrite the diffuse colour (§2.3): ours keeps them apart in any order.
TEST(ReaderMaterial, AmbientAfterDiffuseDoesNotOverwriteIt) {
  raw::Material m = readOneMaterial(oneMaterial([](ChunkWriter& w) {
    w.open(chunk::MAT_DIFFUSE);
    w.color24({0, 200, 0});
    w.close();
    w.open(chunk::MAT_AMBIENT);
    w.color24({50, 0, 0});
    w.close();
  }));
  EXPECT_EQ(m.diffuse->color_24, (raw::Rgb8{0, 200, 0}));
  EXPECT_EQ(m.ambient->color_24, (raw::Rgb8{50, 0, 0}));
}

TEST(ReaderMaterial, UnknownChunksAreSkipped) {
  auto bytes = oneMaterial([](ChunkWriter& w) {
    w.open(0x8001);  // XDATA
    w.str("anything");
    w.close();
    w.open(chunk::MAT_SXP_TEXT_DATA);  // SXP data
    w.u32(0xDEADBEEF);
    w.close();
    w.stringChunk(chunk::MAT_NAME, "after unknown");
    w.open(chunk::MAT_TEXMAP);
    w.open(0x7777);
    w.u8(1);
    w.close();
    w.stringChunk(chunk::MAT_MAPNAME, "T.PNG");
    w.close();
  });
  raw::Material m = readOneMaterial(bytes);
  EXPECT_EQ(m.name, "after unknown");
  EXPECT_EQ(m.map(raw::MapSlot::Texture1)->file, "T.PNG");
}

TEST(ReaderMaterial, StringWithoutNulEndsAtChunkEnd) {
  raw::Material m = readOneMaterial(oneMaterial([](ChunkWriter& w) {
    w.stringChunk(chunk::MAT_NAME, "NoNul", false);
    w.intPercent(chunk::MAT_SHININESS, 5);
  }));
  EXPECT_EQ(m.name, "NoNul");
  EXPECT_EQ(m.shininess->int_value, 5);
}

// lib3ds overruns its 64-byte name buffers (§4.3): names of any length are kept whole.
TEST(ReaderMaterial, TwoHundredCharacterName) {
  const std::string name(200, 'N');
  auto bytes = inMdata([&](ChunkWriter& w) {
    w.open(chunk::MAT_ENTRY);
    w.stringChunk(chunk::MAT_NAME, name);
    w.open(chunk::MAT_DIFFUSE);
    w.color24({1, 2, 3});
    w.close();
    w.close();
    w.open(chunk::NAMED_OBJECT);
    w.str(std::string(150, 'O'));
    w.open(chunk::N_TRI_OBJECT);
    w.open(chunk::POINT_ARRAY);
    w.u16(3);
    for (int i = 0; i < 9; ++i) w.f32(static_cast<float>(i));
    w.close();
    w.open(chunk::FACE_ARRAY);
    w.u16(1);
    w.u16(0), w.u16(1), w.u16(2), w.u16(7);
    w.open(chunk::MSH_MAT_GROUP);
    w.str(name);
    w.u16(1);
    w.u16(0);
    w.close();
    w.close();
    w.close();
    w.close();
  });
  ReadResult r = readBytes(bytes);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.diagnostics.items().empty()) << allDiagnostics(r.diagnostics);
  ASSERT_EQ(r.file.materials.size(), 1u);
  EXPECT_EQ(r.file.materials[0].name, name);
  EXPECT_EQ(r.file.materials[0].diffuse->color_24, (raw::Rgb8{1, 2, 3}));
  ASSERT_EQ(r.file.objects.size(), 1u);
  EXPECT_EQ(r.file.objects[0].name, std::string(150, 'O'));
  EXPECT_EQ(r.file.objects[0].mesh->groups.at(0).material, name);
}

TEST(ReaderMli, MaterialLibraryRoot) {
  w3ds::ChunkWriter w;
  w.open(chunk::MLIBMAGIC);
  for (const char* n : {"LIB A", "LIB B"}) {
    w.open(chunk::MAT_ENTRY);
    w.stringChunk(chunk::MAT_NAME, n);
    w.intPercent(chunk::MAT_SHIN2PCT, 55);
    w.close();
  }
  w.close();
  ReadResult r = readBytes(w.take());
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.diagnostics.items().empty()) << allDiagnostics(r.diagnostics);
  EXPECT_EQ(r.file.root_id, chunk::MLIBMAGIC);
  ASSERT_EQ(r.file.materials.size(), 2u);
  EXPECT_EQ(r.file.materials[0].name, "LIB A");
  EXPECT_EQ(r.file.materials[1].name, "LIB B");
  EXPECT_EQ(r.file.materials[1].shin2pct->int_value, 55);
}

// The table's ids against the values Autodesk's toolkit (3DSFTK.H) gives them, typed here by
// hand: every decoder and the writer use the named constants, so a wrong entry would otherwise
// go unseen (the reader and writer would agree on it).
TEST(ReaderNames, ChunkIdsAreTheToolkitValues) {
  EXPECT_EQ(chunk::M3DMAGIC, 0x4D4D);
  EXPECT_EQ(chunk::MLIBMAGIC, 0x3DAA);
  EXPECT_EQ(chunk::MDATA, 0x3D3D);
  EXPECT_EQ(chunk::MAT_ENTRY, 0xAFFF);
  EXPECT_EQ(chunk::MAT_SHIN2PCT, 0xA041);
  EXPECT_EQ(chunk::LIN_COLOR_F, 0x0013);
  EXPECT_EQ(chunk::FLOAT_PERCENTAGE, 0x0031);
  EXPECT_EQ(chunk::N_TRI_OBJECT, 0x4100);
  EXPECT_EQ(chunk::FACE_ARRAY, 0x4120);
  EXPECT_EQ(chunk::SMOOTH_GROUP, 0x4150);
  EXPECT_EQ(chunk::KFHDR, 0xB00A);
  const uint16_t maps[raw::kMapSlotCount] = {0xA200, 0xA33A, 0xA210, 0xA230, 0xA204, 0xA33C, 0xA33D, 0xA220};
  const uint16_t masks[raw::kMapSlotCount] = {0xA33E, 0xA340, 0xA342, 0xA344, 0xA348, 0xA346, 0xA34A, 0xA34C};
  for (size_t i = 0; i < raw::kMapSlotCount; ++i) {
    EXPECT_EQ(raw::kMapChunkIds[i], maps[i]) << i;
    EXPECT_EQ(raw::kMaskChunkIds[i], masks[i]) << i;
  }
}

TEST(ReaderNames, ChunkNames) {
  EXPECT_EQ(chunkName(0x4D4D), "M3DMAGIC");
  EXPECT_EQ(chunkName(0xA041), "MAT_SHIN2PCT");
  EXPECT_EQ(chunkName(0xAFFF), "MAT_ENTRY");
  EXPECT_EQ(chunkName(0x0002), "M3D_VERSION");
  EXPECT_EQ(chunkName(0xC23D), "CMAGIC");
  EXPECT_EQ(chunkName(0xA35C), "MAT_MAP_ANG");
  EXPECT_EQ(chunkName(0x1234), "0x1234");
  EXPECT_EQ(chunkName(0x0000), "0x0000");
  EXPECT_EQ(chunkName(0xFFFF), "0xFFFF");
}

}  // namespace
}  // namespace p3ds::test
