// raw .3ds material → canonical Material: the field table of docs/FORMAT_3DS.md (materials and
// maps: chunks, tiling bits, 3ds Max's semantics) onto docs/MODEL.md's canonical Phong material
// and 3ds Max's defaults and ranges (docs/MODEL.md §4, §5).
#include "import/material.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/diag.h"

namespace p3ds {
namespace {

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}
// The same for a float (widened exactly), so that callers need no cast.
std::string fmt(float v) { return fmt(static_cast<double>(v)); }

struct Ctx {
  Diagnostics& diag;
  std::string base;  // "MAT_ENTRY[name]"
  uint64_t offset;
  void warn(const std::string& chunk, const std::string& msg) const {
    diag.warnAt(offset, base + "/" + chunk, msg);
  }
  void info(const std::string& chunk, const std::string& msg) const {
    diag.add(Severity::Info, offset, base + "/" + chunk, msg);
  }
};

// A colour chunk → [0,1] colour (resolvedColor's precedence).
glm::vec3 mapColor(const std::optional<raw::ColorChunk>& cc, glm::vec3 fallback, const char* chunk,
                   const Ctx& ctx) {
  if (!cc) return fallback;
  const std::optional<raw::RgbF> rgb = resolvedColor(*cc);
  if (!rgb) {
    ctx.warn(chunk, "colour chunk holds no colour sub-chunk; using the default");
    return fallback;
  }
  if ((cc->lin_color_24 || cc->lin_color_f) && (cc->color_24 || cc->color_f)) {
    ctx.info(chunk,
             "both display and linear colours present; the linear one is used (Autodesk's precedence)");
  }
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) {
    const float v = (*rgb)[static_cast<size_t>(i)];
    if (std::isnan(v)) {
      ctx.warn(chunk, "colour component is NaN; using the default");
      out[i] = fallback[i];
    } else if (v < 0.0f || v > 1.0f) {
      out[i] = std::clamp(v, 0.0f, 1.0f);
      ctx.warn(chunk, "colour component " + fmt(v) + " outside [0,1]; clamped to " + fmt(out[i]));
    } else {
      out[i] = v;
    }
  }
  return out;
}

// A percentage → fraction, clamped to [lo, hi] with a warning; NaN → fallback.
float mapFraction(const raw::Percent& p, float lo_f, float hi_f, float fallback, const char* chunk,
                  const Ctx& ctx) {
  const double f = p.fraction(), lo = static_cast<double>(lo_f), hi = static_cast<double>(hi_f);
  if (std::isnan(f)) {
    ctx.warn(chunk, "percentage is NaN; using the default " + fmt(static_cast<double>(fallback)));
    return fallback;
  }
  if (f < lo || f > hi) {
    const double c = std::clamp(f, lo, hi);
    ctx.warn(chunk, "percentage " + fmt(f * 100.0) + " % outside [" + fmt(lo * 100.0) + ", " +
                        fmt(hi * 100.0) + "] %; clamped to " + fmt(c * 100.0) + " %");
    return static_cast<float>(c);
  }
  return static_cast<float>(f);
}

const char* slotChunkName(raw::MapSlot s) {
  switch (s) {
    case raw::MapSlot::Texture1:
      return "MAT_TEXMAP";
    case raw::MapSlot::Texture2:
      return "MAT_TEX2MAP";
    case raw::MapSlot::Opacity:
      return "MAT_OPACMAP";
    case raw::MapSlot::Bump:
      return "MAT_BUMPMAP";
    case raw::MapSlot::Specular:
      return "MAT_SPECMAP";
    case raw::MapSlot::Shininess:
      return "MAT_SHINMAP";
    case raw::MapSlot::SelfIllum:
      return "MAT_SELFIMAP";
    case raw::MapSlot::Reflection:
      return "MAT_REFLMAP";
  }
  return "MAT_?MAP";
}

constexpr uint16_t TEX_DECAL = 0x0001, TEX_MIRROR = 0x0002, TEX_INVERT = 0x0008, TEX_NOWRAP = 0x0010,
                   TEX_SAT = 0x0020, TEX_ALPHA_SOURCE = 0x0040, TEX_TINT = 0x0080,
                   TEX_DONT_USE_ALPHA = 0x0100, TEX_RGB_TINT = 0x0200;

float finiteOr(std::optional<float> v, float fallback, const std::string& chunk, const char* what,
               const Ctx& ctx) {
  if (!v) return fallback;
  if (!std::isfinite(*v)) {
    ctx.warn(chunk, std::string(what) + " is not finite; using " + fmt(fallback));
    return fallback;
  }
  return *v;
}

std::optional<TextureMap> mapTexture(const raw::MapBlock& blk, raw::MapSlot slot, const Ctx& ctx) {
  const std::string chunk = slotChunkName(slot);
  const Ctx mctx{ctx.diag, ctx.base, blk.offset};
  if (!blk.file || blk.file->empty()) {
    mctx.warn(chunk, "map without a file name (MAT_MAPNAME); map ignored");
    return std::nullopt;
  }
  TextureMap m;
  m.file = *blk.file;
  if (blk.amount) {
    m.amount = mapFraction(*blk.amount, 0.0f, 1.0f, 1.0f, (chunk + "/amount").c_str(), mctx);
  } else {
    mctx.warn(chunk, "map has no amount percentage; using 100 %");
    m.amount = 1.0f;
  }
  std::optional<uint16_t> flags = blk.tiling;
  if (!flags && blk.tiling_old) flags = blk.tiling_old;
  const uint16_t f = flags.value_or(0);
  m.tiling = tilingFromFlags(f);
  m.invert = (f & TEX_INVERT) != 0;
  m.alpha_source = (f & TEX_ALPHA_SOURCE) != 0;
  if ((f & TEX_DECAL) && !(f & TEX_NOWRAP) && !(f & TEX_MIRROR)) {
    mctx.warn(chunk + "/MAT_MAP_TILING",
              "decal with tiling (\"Both\") has no documented compositing; treated as no repeat");
  }
  if (f & (TEX_TINT | TEX_RGB_TINT))
    mctx.warn(chunk + "/MAT_MAP_TILING", "map tint (luma/RGB) is not modelled; ignored");
  if (f & TEX_SAT)
    mctx.info(chunk + "/MAT_MAP_TILING", "summed-area filtering requested; ordinary filtering is used");
  if (f & TEX_DONT_USE_ALPHA)
    mctx.info(chunk + "/MAT_MAP_TILING", "ignore-alpha flag kept only in source_3ds");
  if (f & ~(TEX_DECAL | TEX_MIRROR | 0x0004 | TEX_INVERT | TEX_NOWRAP | TEX_SAT | TEX_ALPHA_SOURCE |
            TEX_TINT | TEX_DONT_USE_ALPHA | TEX_RGB_TINT)) {
    mctx.warn(chunk + "/MAT_MAP_TILING", "unknown tiling bits " + hexOffset(f) + " ignored");
  }

  // Blur: MAT_MAP_TEXBLUR is a fraction; the old chunk converts as (v − 1)/7 (MAXIMP).
  if (blk.blur) {
    m.blur = finiteOr(blk.blur, 0.0f, chunk + "/MAT_MAP_TEXBLUR", "blur", mctx);
  } else if (blk.blur_old) {
    m.blur = (finiteOr(blk.blur_old, 1.0f, chunk + "/MAT_MAP_TEXBLUR_OLD", "blur", mctx) - 1.0f) / 7.0f;
  }
  if (m.blur < 0.0f || m.blur > 1.0f) {
    const float c = std::clamp(m.blur, 0.0f, 1.0f);
    mctx.warn(chunk + "/MAT_MAP_TEXBLUR", "blur " + fmt(m.blur) + " outside [0,1]; clamped to " + fmt(c));
    m.blur = c;
  }

  // Tiling (scale): 0 means "not set" in practice (FTK writes 1 only when ≠ 1; Assimp replaces 0).
  auto scale = [&](const std::optional<float>& v, const char* name) {
    float s = finiteOr(v, 1.0f, chunk + "/" + name, "scale", mctx);
    if (s == 0.0f) {
      mctx.warn(chunk + "/" + name, "scale 0; using 1");
      s = 1.0f;
    }
    return s;
  };
  m.uv_scale = {scale(blk.u_scale, "MAT_MAP_USCALE"), scale(blk.v_scale, "MAT_MAP_VSCALE")};
  // Offsets and angle into 3ds Max's UI convention: U as stored, V and the angle negated.
  const float uo = finiteOr(blk.u_offset, 0.0f, chunk + "/MAT_MAP_UOFFSET", "U offset", mctx);
  const float vo = finiteOr(blk.v_offset, 0.0f, chunk + "/MAT_MAP_VOFFSET", "V offset", mctx);
  const float ang = finiteOr(blk.rotation_deg, 0.0f, chunk + "/MAT_MAP_ANG", "angle", mctx);
  m.uv_offset = {uo, vo == 0.0f ? 0.0f : -vo};
  m.uv_rotation_deg = ang == 0.0f ? 0.0f : -ang;  // (no −0 in the canonical values)
  if (m.tiling == Tiling::Mirror && (f & TEX_NOWRAP)) {
    mctx.info(chunk + "/MAT_MAP_TILING", "mirror and no-wrap both set; mirror wins (MAXIMP)");
  }
  if (blk.col1 || blk.col2 || blk.rcol || blk.gcol || blk.bcol) {
    if (!(f & (TEX_TINT | TEX_RGB_TINT))) mctx.info(chunk, "tint colours present but tinting is off");
  }
  if (blk.bump_percent)
    mctx.info(chunk + "/MAT_BUMP_PERCENT",
              "bump amount " + std::to_string(*blk.bump_percent) + " kept in source_3ds");
  return m;
}

}  // namespace

MapChannel channelForSlot(raw::MapSlot slot) {
  switch (slot) {
    case raw::MapSlot::Texture1:
      return MapChannel::Diffuse;
    case raw::MapSlot::Texture2:
      return MapChannel::Texture2;
    case raw::MapSlot::Opacity:
      return MapChannel::Opacity;
    case raw::MapSlot::Bump:
      return MapChannel::Bump;
    case raw::MapSlot::Specular:
      return MapChannel::Specular;
    case raw::MapSlot::Shininess:
      return MapChannel::SpecularLevel;
    case raw::MapSlot::SelfIllum:
      return MapChannel::SelfIllum;
    case raw::MapSlot::Reflection:
      return MapChannel::Reflection;
  }
  return MapChannel::Diffuse;
}

Tiling tilingFromFlags(uint16_t flags) {
  if (flags & TEX_MIRROR) return Tiling::Mirror;
  if (flags & (TEX_NOWRAP | TEX_DECAL)) return Tiling::Clamp;
  return Tiling::Wrap;
}

Material mapMaterial(const raw::Material& raw, Diagnostics& diag) {
  Material m;
  // The name is bytes from the file; Diagnostic::str() escapes its control characters.
  const Ctx ctx{diag, "MAT_ENTRY[" + raw.name.value_or("") + "]", raw.offset};
  if (raw.name) {
    m.name = *raw.name;
  } else {
    ctx.warn("MAT_NAME", "material has no name");
  }
  const Material def;
  m.ambient = mapColor(raw.ambient, def.ambient, "MAT_AMBIENT", ctx);
  m.diffuse = mapColor(raw.diffuse, def.diffuse, "MAT_DIFFUSE", ctx);
  m.specular = mapColor(raw.specular, def.specular, "MAT_SPECULAR", ctx);

  // Glossiness = MAT_SHININESS as a fraction (3ds Max Glossiness, NOT an exponent);
  // level = MAT_SHIN2PCT / 100, range [0, 9.99] (SDK paramblock 0–999 %).
  if (raw.shininess)
    m.glossiness = mapFraction(*raw.shininess, 0.0f, 1.0f, def.glossiness, "MAT_SHININESS", ctx);
  if (raw.shin2pct)
    m.specular_level = mapFraction(*raw.shin2pct, 0.0f, 9.99f, def.specular_level, "MAT_SHIN2PCT", ctx);
  if (raw.shin3pct)
    ctx.info("MAT_SHIN3PCT", "undocumented third shininess percentage; kept in source_3ds only");

  if (raw.transparency) {
    const float t = mapFraction(*raw.transparency, 0.0f, 1.0f, 0.0f, "MAT_TRANSPARENCY", ctx);
    m.opacity = 1.0f - t;
  }
  if (raw.xpfall || raw.use_xpfall || raw.xpfallin) {
    if (raw.use_xpfall) ctx.warn("MAT_XPFALL", "transparency falloff is not modelled; kept in source_3ds");
  }
  if (raw.refblur && raw.use_refblur)
    ctx.warn("MAT_REFBLUR", "reflection blur is not modelled; kept in source_3ds");
  if (raw.additive)
    ctx.warn("MAT_ADDITIVE", "additive transparency is not modelled (filter opacity is used)");
  if (raw.decal) ctx.info("MAT_DECAL", "material decal flag kept in source_3ds only");
  if (raw.facemap) ctx.warn("MAT_FACEMAP", "face mapping is not modelled; the mesh UVs are used");
  if (raw.supersample) ctx.info("MAT_SUPERSMP", "supersampling flag kept in source_3ds only");
  if (raw.wireabs || raw.wire_size) {
    // MAT_WIRESIZE is written by 3ds Max on every material (1.0): only odd values are news.
    if (raw.wire && raw.wire_size && *raw.wire_size != 1.0f)
      ctx.info("MAT_WIRESIZE", "wire size kept in source_3ds only");
  }
  if (raw.acubic) ctx.info("MAT_ACUBIC", "automatic reflection map parameters kept in source_3ds only");

  // Self-illumination: MAT_SELF_ILPCT; the legacy MAT_SELF_ILLUM flag alone means "on" (1.0).
  if (raw.self_ilpct) {
    m.self_illum = mapFraction(*raw.self_ilpct, 0.0f, 1.0f, 0.0f, "MAT_SELF_ILPCT", ctx);
  } else if (raw.self_illum) {
    m.self_illum = 1.0f;
    ctx.warn("MAT_SELF_ILLUM", "legacy self-illumination flag without a percentage; using 100 %");
  }

  m.two_sided = raw.two_side;
  m.wire = raw.wire;
  // Soften: 0.6 when the legacy MAT_PHONGSOFT flag is present, else 0 (3ds Max 8 manual p. 1335).
  m.soften = raw.phongsoft ? 0.6f : 0.0f;

  // Shading: 3 Phong → Phong. 1 flat → Phong with face normals. 2 Gouraud → Phong evaluated per
  // pixel (3DS's Gouraud lit the vertices with the same lobe and interpolated colours; we keep the
  // lobe and lose the interpolation). 4 metal → Phong (the metal highlight is not modelled).
  // 0 wire → Phong, flagged wire (rendered solid). Absent → Phong.
  m.shader = Shader::Phong;
  if (raw.shading) {
    switch (*raw.shading) {
      case 0:
        m.wire = true;
        ctx.warn("MAT_SHADING", "wire shading (0) is rendered as a solid Phong surface");
        break;
      case 1:
        m.faceted = true;
        break;
      case 2:
        ctx.warn("MAT_SHADING", "Gouraud shading (2) is evaluated per pixel with the Phong law");
        break;
      case 3:
        break;
      case 4:
        ctx.warn("MAT_SHADING",
                 "metal shading (4) is approximated by Phong (specular colour kept as stored)");
        break;
      default:
        ctx.warn("MAT_SHADING", "unknown shading value " + std::to_string(*raw.shading) + "; using Phong");
        break;
    }
  }

  for (size_t i = 0; i < raw::kMapSlotCount; ++i) {
    const auto slot = static_cast<raw::MapSlot>(i);
    if (const auto& blk = raw.maps[i]) {
      if (auto tm = mapTexture(*blk, slot, ctx)) m.map(channelForSlot(slot)) = std::move(*tm);
    }
    if (const auto& mask = raw.masks[i]) {
      ctx.diag.warnAt(mask->offset, ctx.base + "/" + slotChunkName(slot) + " mask",
                      "map masks are not modelled; ignored");
    }
  }
  if (m.map(MapChannel::SpecularLevel) && m.specular_level == 0.0f) {
    ctx.warn("MAT_SHINMAP", "shininess map on a material with specular level 0: the map has no effect");
  }
  return m;
}

std::optional<raw::RgbF> resolvedColor(const raw::ColorChunk& c) {
  // Autodesk's readers (the 3DS File Toolkit, 3ds Max's 3DS importer) let a linear chunk win
  // over a display one whatever the order; within a kind the float one wins (more precise).
  auto from8 = [](const raw::Rgb8& v) {
    return raw::RgbF{static_cast<float>(v[0]) / 255.0f, static_cast<float>(v[1]) / 255.0f,
                     static_cast<float>(v[2]) / 255.0f};
  };
  if (c.lin_color_f) return *c.lin_color_f;
  if (c.lin_color_24) return from8(*c.lin_color_24);
  if (c.color_f) return *c.color_f;
  if (c.color_24) return from8(*c.color_24);
  return std::nullopt;
}

}  // namespace p3ds
