// Which side of a surface is seen: 3ds Max renders a face whose material is not 2-sided from
// its front only (the side its vertices wind counter-clockwise around; a sphere or box from
// outside), unless "Force 2-Sided".
// Quads seen head-on, lit head-on: a drawn quad's pixels equal its diffuse colour exactly
// (N·L = 1, no ambient, no specular); an undrawn one leaves the background, or what is behind.
#include <gtest/gtest.h>

#include "tracer/embree_accel.h"
#include "tracer/render.h"

namespace p3ds {
namespace {

const glm::vec3 kBackground(0.2f, 0.3f, 0.4f);

// The quad [-h,h]² at height z, facing +z (toward the camera at (0,0,1)) or -z (away from it).
TriMesh quad(float z, bool faces_camera, int material, float h = 1.0f) {
  TriMesh q;
  q.positions = {{-h, -h, z}, {h, -h, z}, {h, h, z}, {-h, h, z}};
  const glm::vec3 n(0, 0, faces_camera ? 1.0f : -1.0f);
  q.normals = {n, n, n, n};
  q.indices =
      faces_camera ? std::vector<uint32_t>{0, 1, 2, 0, 2, 3} : std::vector<uint32_t>{0, 2, 1, 0, 3, 2};
  q.primitives.push_back({material, 0, 6});
  return q;
}

Material matte(glm::vec3 diffuse, bool two_sided) {
  Material m;
  m.ambient = glm::vec3(0.0f);
  m.diffuse = diffuse;
  m.specular_level = 0.0f;
  m.two_sided = two_sided;
  return m;
}

// Camera at (0,0,1) looking down -z with a 90° field of view (the quad at z = 0 fills the image),
// one directional light travelling along -z, no ambient, one sample through each pixel centre.
Scene headOn() {
  Scene s;
  s.camera.eye = {0, 0, 1};
  s.camera.fov_deg = 90;
  s.image.width = s.image.height = 8;
  s.image.spp = 1;
  s.image.background = kBackground;
  s.ambient = glm::vec3(0.0f);
  s.shadows = false;
  LightDesc l;
  l.type = LightDesc::Type::Directional;
  l.direction = {0, 0, -1};
  s.lights.push_back(l);
  return s;
}

void addMesh(Scene& s, TriMesh m) {
  s.meshes.push_back(std::move(m));
  ObjectDesc o;
  o.type = ObjectDesc::Type::Mesh;
  o.mesh = static_cast<int>(s.meshes.size()) - 1;
  s.objects.push_back(o);
}

// Every pixel of the 8×8 image equals `want`.
void expectAll(const Scene& s, const RenderOptions& opt, glm::vec3 want, const char* what) {
  RenderResult r;
  Diagnostics d;
  ASSERT_TRUE(render(s, opt, r, d)) << what;
  for (int y = 0; y < s.image.height; ++y)
    for (int x = 0; x < s.image.width; ++x)
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(r.image.at(x, y)[c], want[c], 1e-6f) << what << " at " << x << "," << y;
}

TEST(Sides, OneSidedFaceIsSeenFromItsFrontOnly) {
  const glm::vec3 red(0.8f, 0.1f, 0.1f);
  Scene front = headOn();
  front.materials.push_back(matte(red, false));
  addMesh(front, quad(0.0f, true, 0));
  expectAll(front, {}, red, "one-sided, front");

  Scene back = headOn();
  back.materials.push_back(matte(red, false));
  addMesh(back, quad(0.0f, false, 0));
  expectAll(back, {}, kBackground, "one-sided, back");

  // A face in no primitive has the default material, which is not 2-sided either.
  back.meshes[0].primitives.clear();
  expectAll(back, {}, kBackground, "default material, back");
}

TEST(Sides, TwoSidedMaterialOrForceTwoSidedShadesTheBackFacingTheViewer) {
  const glm::vec3 red(0.8f, 0.1f, 0.1f);
  Scene s = headOn();
  s.materials.push_back(matte(red, true));
  addMesh(s, quad(0.0f, false, 0));
  expectAll(s, {}, red, "two-sided, back");  // the normal turned to the viewer: N·L = 1

  s.materials[0].two_sided = false;
  RenderOptions force;
  force.force_two_sided = true;
  expectAll(s, force, red, "force two-sided, back");
}

TEST(Sides, ARayGoesThroughABackFaceToWhatIsBehind) {
  const glm::vec3 red(0.8f, 0.1f, 0.1f), green(0.1f, 0.7f, 0.2f);
  Scene s = headOn();
  s.materials.push_back(matte(red, false));
  s.materials.push_back(matte(green, false));
  addMesh(s, quad(0.0f, false, 0));        // nearer, seen from behind
  addMesh(s, quad(-0.5f, true, 1, 2.0f));  // farther, facing the camera, filling the image too
  expectAll(s, {}, green, "behind a back face");
  // Both in one mesh: the filter works per triangle.
  Scene one = headOn();
  one.materials = s.materials;
  TriMesh a = quad(0.0f, false, 0), b = quad(-0.5f, true, 1, 2.0f);
  for (uint32_t& i : b.indices) i += 4;
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
  a.indices.insert(a.indices.end(), b.indices.begin(), b.indices.end());
  a.primitives.push_back({1, 6, 6});
  addMesh(one, a);
  expectAll(one, {}, green, "behind a back face, one mesh");
  // Made 2-sided, the nearer quad hides the farther one.
  one.materials[0].two_sided = true;
  expectAll(one, {}, red, "two-sided in front");
}

// Closed primitives: a transparent sphere or box (opacity ½) seen head-on at the image centre,
// lit head-on. Colour = own + (1 − opacity)·behind with own = ½·D at N·L = 1. One-sided: the
// ray behind the front meets the inner wall from behind and goes on to the background:
// ½D + ½bg. Two-sided: the inner wall (normal turned to the viewer, N·L = 1) is one more layer:
// ½D + ½(½D + ½bg).
TEST(Sides, TransparentSphereAndBoxShowTheirInnerWallOnlyWhenTwoSided) {
  const glm::vec3 D(0.6f, 0.3f, 0.9f);
  for (ObjectDesc::Type type : {ObjectDesc::Type::Sphere, ObjectDesc::Type::Box}) {
    Scene s = headOn();
    s.camera.eye = {0, 0, 5};
    s.camera.fov_deg = 30;
    s.image.width = s.image.height = 9;  // the centre pixel's ray is the axis
    Material m = matte(D, false);
    m.opacity = 0.5f;
    s.materials.push_back(m);
    ObjectDesc o;
    o.type = type;
    o.radius = 1.0f;
    o.size = glm::vec3(2.0f);
    o.material = 0;
    s.objects.push_back(o);
    for (bool two : {false, true}) {
      s.materials[0].two_sided = two;
      RenderResult r;
      Diagnostics d;
      ASSERT_TRUE(render(s, {}, r, d));
      const glm::vec3 want =
          two ? 0.5f * D + 0.5f * (0.5f * D + 0.5f * kBackground) : 0.5f * D + 0.5f * kBackground;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(r.image.at(4, 4)[c], want[c], 1e-5f)
            << (type == ObjectDesc::Type::Sphere ? "sphere" : "box") << " two_sided " << two;
    }
  }
}

// A camera inside an opaque one-sided sphere sees through it; made 2-sided (or forced), it sees
// the inner wall, lit from the centre by a point light at the eye (N·L = 1 where the ray meets
// the wall head-on: the centre pixel).
TEST(Sides, CameraInsideASphere) {
  const glm::vec3 D(0.3f, 0.6f, 0.2f);
  Scene s = headOn();
  s.camera.eye = {0, 0, 0};
  s.camera.target = {0, 0, -1};
  s.image.width = s.image.height = 9;
  s.lights[0].type = LightDesc::Type::Point;
  s.lights[0].position = {0, 0, 0};
  s.materials.push_back(matte(D, false));
  ObjectDesc o;
  o.type = ObjectDesc::Type::Sphere;
  o.radius = 3.0f;
  o.material = 0;
  s.objects.push_back(o);
  RenderResult r;
  Diagnostics d;
  ASSERT_TRUE(render(s, {}, r, d));
  for (int c = 0; c < 3; ++c) EXPECT_EQ(r.image.at(4, 4)[c], kBackground[c]);
  RenderOptions force;
  force.force_two_sided = true;
  ASSERT_TRUE(render(s, force, r, d));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.image.at(4, 4)[c], D[c], 1e-5f);
  s.materials[0].two_sided = true;
  ASSERT_TRUE(render(s, {}, r, d));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.image.at(4, 4)[c], D[c], 1e-5f);
}

TEST(Sides, OneSidedTrianglesFollowTheMaterials) {
  Scene s;
  s.materials.push_back(matte(glm::vec3(1.0f), false));
  s.materials.push_back(matte(glm::vec3(1.0f), true));
  TriMesh m = quad(0.0f, true, 0);  // triangles 0, 1: material 0 (one-sided)
  m.primitives[0].index_count = 3;
  m.primitives.push_back({1, 3, 3});  // triangle 1: material 1 (2-sided)
  s.meshes.push_back(m);
  s.meshes.push_back(quad(0.0f, true, 1));  // all 2-sided: no entry
  s.meshes.push_back(quad(0.0f, true, 7));  // not a material of the scene: the default
  const auto f = oneSidedTriangles(s);
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0], (std::vector<uint8_t>{1, 0}));
  EXPECT_TRUE(f[1].empty());
  EXPECT_EQ(f[2], (std::vector<uint8_t>{1, 1}));
}

TEST(Sides, MeshAccelRejectsFlagsOfTheWrongLength) {
  std::vector<TriMesh> meshes{quad(0.0f, true, 0)};
  MeshAccel accel;
  const std::string e = accel.build(meshes, {{1, 1, 1}});
  EXPECT_NE(e.find("3 triangles given for mesh 0, which has 2"), std::string::npos) << e;
  // Occlusion counts both sides: a shadow ray meets the quad from behind as from the front.
  ASSERT_EQ(accel.build(meshes, {{1, 1}}), "");
  EXPECT_TRUE(accel.occluded(Ray{glm::vec3(0, 0, -1), glm::vec3(0, 0, 1)}, 0.0f, 10.0f));
  EXPECT_TRUE(accel.occluded(Ray{glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)}, 0.0f, 10.0f));
  MeshHit h;
  EXPECT_TRUE(accel.intersect(Ray{glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)}, 0.0f, 10.0f, h));   // front
  EXPECT_FALSE(accel.intersect(Ray{glm::vec3(0, 0, -1), glm::vec3(0, 0, 1)}, 0.0f, 10.0f, h));  // back
}

}  // namespace
}  // namespace p3ds
