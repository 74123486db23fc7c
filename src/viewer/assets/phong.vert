// 3ds Max law, vertex stage: world-space position and normal for the fragment stage, which
// evaluates the law per pixel (phong.frag). uv is glTF's TEXCOORD_0 (v = 1 − v of the .3ds).
varying vec3 vWorldPos;
varying vec3 vWorldNormal;
varying vec2 vUv;
void main() {
  vec4 wp = modelMatrix * vec4(position, 1.0);
  vWorldPos = wp.xyz;
  vWorldNormal = transpose(inverse(mat3(modelMatrix))) * normal;
  vUv = uv;
  gl_Position = projectionMatrix * viewMatrix * wp;
}
