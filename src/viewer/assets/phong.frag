// 3ds Max's Phong/Blinn law (docs/MODEL.md §2), per pixel, in display space: the same steps as
// model/shading.h and the tracer (tracer/render.cpp surfaceAt/shadeHit), in float.
//   per light with N·L > 0: diffuse += (N·L)·C; c = R·V (Phong) or N·H (Blinn), clamped to
//   [0, 1]; Soften: c·s(N·L/soften) where N·L < soften, s(r) = r(2 − r); lobe = c^n (or the
//   constant-k variants); specular += lobe·C.
//   then: mono self-illum si dims ambient and diffuse by (1 − si) and adds si·diffuse colour
//   (colour mode adds the colour); final = opacity·(A + D + self) + level·S·specular colour,
//   clamped to [0, 1] and written as is: no tone mapping, no colour-space conversion.
// The surface faces the viewer as in the tracer: when the geometric normal (oriented like the
// interpolated one) points away from the eye both are flipped; one-sided materials never get
// here from behind (the material culls back faces, as the tracer's intersection filter skips
// them). A sphere from a scene file is intersected exactly (uSphere), so its normal is the
// analytic one and not the tessellation's.
#define MAX_LIGHTS 8
uniform vec3 uAmbientLight;
uniform int uNumLights;
uniform vec4 uLight[MAX_LIGHTS];       // xyz: position (w = 1) or direction toward the light (w = 0)
uniform vec3 uLightColor[MAX_LIGHTS];  // colour × multiplier; no distance attenuation
uniform vec3 uTerms;                   // 1/0: ambient, diffuse (with self-illum), specular

uniform vec3 uAmbient, uDiffuse, uSpecular;
uniform float uLevel, uN, uSoften, uK, uOpacity, uSelfIllum;
uniform int uPath;      // 0 no highlight, 1 Soften, 2 k inside the power, 3 k outside
uniform bool uBlinn;
uniform int uSelfMode;  // 0 none, 1 mono, 2 colour
uniform vec3 uSelfColor;
uniform vec4 uSphere;   // centre, radius (radius 0: a mesh)

// Maps: the affine t = A·uv + b in the .3ds UV space (model/mapping.h uvAffine), then the
// tiling (0 wrap, 1 mirror, 2 clamp: no texel outside [0,1]²), the texel at (t.x, 1 − t.y).
struct MapParams {
  bool on;
  vec4 A;     // a, b, c, d
  vec2 b;
  int tiling;
  float amount;
  bool invert;
};
uniform MapParams uMapDiffuse, uMapSpecular, uMapLevel, uMapOpacity, uMapSelf, uMapGloss;
uniform sampler2D uTexDiffuse, uTexSpecular, uTexLevel, uTexOpacity, uTexSelf, uTexGloss;
uniform float uGlossiness;  // base glossiness fraction (a glossiness map changes n per pixel)

varying vec3 vWorldPos;
varying vec3 vWorldNormal;
varying vec2 vUv;

float safePow(float x, float n) {
  if (!(x > 0.0)) return 0.0;
  if (x >= 1.0) return 1.0;
  float l = n * log2(x);
  return l < -100.0 ? 0.0 : exp2(l);
}

bool lookupMap(MapParams m, sampler2D tex, vec2 uv3, out vec3 texel) {
  vec2 t = vec2(m.A.x * uv3.x + m.A.y * uv3.y, m.A.z * uv3.x + m.A.w * uv3.y) + m.b;
  vec2 dx = dFdx(t), dy = dFdy(t);
  vec2 w;
  if (m.tiling == 0) {
    w = t - floor(t);
  } else if (m.tiling == 1) {
    vec2 k = t - 2.0 * floor(t * 0.5);
    w = vec2(k.x <= 1.0 ? k.x : 2.0 - k.x, k.y <= 1.0 ? k.y : 2.0 - k.y);
  } else {
    if (t.x < 0.0 || t.x > 1.0 || t.y < 0.0 || t.y > 1.0) return false;
    w = t;
  }
  texel = textureGrad(tex, vec2(w.x, 1.0 - w.y), vec2(dx.x, -dx.y), vec2(dy.x, -dy.y)).rgb;
  if (m.invert) texel = vec3(1.0) - texel;
  return true;
}

float monoOf(vec3 c) { return (c.r + c.g + c.b) / 3.0; }

void main() {
  vec3 P = vWorldPos;
  vec3 d = normalize(P - cameraPosition);  // the camera ray through this pixel
  vec3 N, Ng;
  if (uSphere.w > 0.0) {
    vec3 f = cameraPosition - uSphere.xyz;
    float b = dot(f, d);
    vec3 g = f - b * d;
    float r2 = uSphere.w * uSphere.w;
    float disc = r2 - dot(g, g);
    if (disc >= 0.0) {
      float sq = sqrt(disc);
      float c = dot(f, f) - r2;
      float q = b > 0.0 ? -b - sq : -b + sq;
      float t0 = c / q, t1 = q;
      float t = min(t0, t1) > 0.0 ? min(t0, t1) : max(t0, t1);
      if (t > 0.0) P = cameraPosition + t * d;
    }
    N = Ng = normalize(P - uSphere.xyz);
  } else {
    Ng = normalize(cross(dFdx(P), dFdy(P)));
    float nl = length(vWorldNormal);
    N = nl > 0.0 ? vWorldNormal / nl : Ng;
    if (dot(N, Ng) < 0.0) Ng = -Ng;
  }
  if (dot(Ng, d) > 0.0) {
    N = -N;
    Ng = -Ng;
  }
  vec3 V = -d;
  vec2 uv3 = vec2(vUv.x, 1.0 - vUv.y);  // glTF UV → .3ds UV (V up)

  vec3 amb = uAmbient, dif = uDiffuse, spe = uSpecular;
  float level = uLevel, op = uOpacity, si = uSelfIllum, n = uN;
  vec3 tx;
  if (uMapDiffuse.on && lookupMap(uMapDiffuse, uTexDiffuse, uv3, tx)) dif = dif + (tx - dif) * uMapDiffuse.amount;
  if (uMapSpecular.on && lookupMap(uMapSpecular, uTexSpecular, uv3, tx)) spe = spe + (tx - spe) * uMapSpecular.amount;
  if (uMapLevel.on && lookupMap(uMapLevel, uTexLevel, uv3, tx))
    level = level * ((1.0 - uMapLevel.amount) + uMapLevel.amount * monoOf(tx));
  if (uMapOpacity.on && lookupMap(uMapOpacity, uTexOpacity, uv3, tx)) op = op + (monoOf(tx) - op) * uMapOpacity.amount;
  if (uMapSelf.on && lookupMap(uMapSelf, uTexSelf, uv3, tx)) si = si + (monoOf(tx) - si) * uMapSelf.amount;
  if (uMapGloss.on && lookupMap(uMapGloss, uTexGloss, uv3, tx)) {
    float g = clamp(uGlossiness + (monoOf(tx) - uGlossiness) * uMapGloss.amount, 0.0, 1.0);
    n = exp2(10.0 * g) * (uBlinn ? 4.0 : 1.0);
  }

  vec3 accD = vec3(0.0), accS = vec3(0.0);
  for (int i = 0; i < MAX_LIGHTS; ++i) {
    if (i >= uNumLights) break;
    vec3 L = uLight[i].w > 0.5 ? uLight[i].xyz - P : uLight[i].xyz;
    float len = length(L);
    if (!(len > 0.0)) continue;
    L /= len;
    float NL = dot(N, L);
    if (NL <= 0.0) continue;
    accD += NL * uLightColor[i];
    if (uPath == 0) continue;
    float c = uBlinn ? dot(N, normalize(L + V)) : dot(2.0 * NL * N - L, V);
    c = clamp(c, 0.0, 1.0);
    if (c <= 0.0) continue;
    float lobe;
    if (uPath == 1) {
      if (NL < uSoften) {
        float r = NL / uSoften;
        c *= r * (2.0 - r);
      }
      lobe = safePow(c, n);
    } else if (uPath == 2) {
      lobe = safePow(uK * c, n);
    } else {
      lobe = uK * safePow(c, n);
    }
    accS += lobe * uLightColor[i];
  }

  float scale = 1.0;
  vec3 self = vec3(0.0);
  if (uSelfMode == 1) {
    si = clamp(si, 0.0, 1.0);
    scale = 1.0 - si;
    self = si * dif;
  } else if (uSelfMode == 2) {
    self = uSelfColor;
  }
  vec3 A = scale * uAmbientLight * amb;
  vec3 D = scale * accD * dif;
  vec3 S = level * accS * spe;
  op = clamp(op, 0.0, 1.0);
  vec3 total = op * (uTerms.x * A + uTerms.y * (D + self)) + uTerms.z * S;
  // Blending ONE, ONE_MINUS_SRC_ALPHA: what is behind shows through by (1 − opacity), as the
  // tracer's opacity ray adds it; the highlight is not dimmed.
  gl_FragColor = vec4(clamp(total, 0.0, 1.0), op);
}
