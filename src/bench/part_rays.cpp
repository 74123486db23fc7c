// Part "rays": rays per second of the tracer, of Embree through the tracer's MeshAccel, and of
// a bare analytic intersection loop (the floor: what intersecting costs with nothing else).
//
// Scene (reference/performance_floors.md): a unit sphere on a 5 × 0.5 × 5 box, two point lights,
// a 40° camera, hard shadows. The analytic and Embree loops trace the same camera rays
// (precomputed, one per sample position of a 2×2 jittered grid per pixel) and find the nearest
// hit only; the tracer's figure counts primary + shadow rays over its render time and includes
// shading, so it is the pipeline's rate, not the intersector's.
#include <cmath>
#include <limits>
#include <thread>

#include "bench/parts.h"
#include "bench/scenes.h"
#include "tracer/embree_accel.h"
#include "scene/mesh_shapes.h"
#include "tracer/geometry.h"
#include "tracer/render.h"

namespace p3ds::bench {

namespace {

constexpr float kPiF = 3.14159265358979323846f;

Scene floorScene(int size, int spp) {
  Scene s;
  s.camera.eye = glm::vec3(0.0f, 2.6f, 6.0f);
  s.camera.target = glm::vec3(0.0f, 0.4f, 0.0f);
  s.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  s.camera.fov_deg = 40.0f;
  s.image.width = s.image.height = size;
  s.image.spp = spp;
  s.ambient = glm::vec3(0.15f);
  s.shadows = true;
  LightDesc a, b;
  a.type = b.type = LightDesc::Type::Point;
  a.position = glm::vec3(-3.0f, 5.0f, 4.0f);
  b.position = glm::vec3(4.0f, 3.0f, 2.0f);
  b.color = glm::vec3(0.5f);
  s.lights = {a, b};
  s.materials.push_back(figureBaseMaterial());
  ObjectDesc sphere;
  sphere.type = ObjectDesc::Type::Sphere;
  sphere.center = glm::vec3(0.0f, 1.0f, 0.0f);
  sphere.radius = 1.0f;
  sphere.material = 0;
  ObjectDesc box;
  box.type = ObjectDesc::Type::Box;
  box.center = glm::vec3(0.0f, -0.25f, 0.0f);
  box.size = glm::vec3(5.0f, 0.5f, 5.0f);
  box.material = 0;
  s.objects = {sphere, box};
  return s;
}

Scene meshScene(const Scene& analytic) {
  Scene s = analytic;
  s.objects.clear();
  s.meshes = {uvSphereMesh(glm::vec3(0, 1, 0), 1.0f, 100, 100), boxMesh(glm::vec3(0, -0.25f, 0), glm::vec3(5, 0.5f, 5))};
  for (int i = 0; i < 2; ++i) {
    ObjectDesc o;
    o.type = ObjectDesc::Type::Mesh;
    o.mesh = i;
    s.objects.push_back(o);
  }
  return s;
}

struct Rays {
  std::vector<float> ox, oy, oz, dx, dy, dz;
  size_t size() const { return ox.size(); }
};

Rays cameraRays(const Scene& s, int sub) {
  Rays r;
  const int W = s.image.width, H = s.image.height;
  uint64_t h = 0x9E3779B97F4A7C15ull;
  auto rnd = [&] {
    h ^= h << 13, h ^= h >> 7, h ^= h << 17;
    return static_cast<float>(h >> 40) * (1.0f / 16777216.0f);
  };
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int j = 0; j < sub; ++j)
        for (int i = 0; i < sub; ++i) {
          const float px = static_cast<float>(x) + (static_cast<float>(i) + rnd()) / static_cast<float>(sub);
          const float py = static_cast<float>(y) + (static_cast<float>(j) + rnd()) / static_cast<float>(sub);
          const CameraRay cr = cameraRay(s.camera, W, H, px, py);
          r.ox.push_back(cr.origin.x), r.oy.push_back(cr.origin.y), r.oz.push_back(cr.origin.z);
          r.dx.push_back(cr.direction.x), r.dy.push_back(cr.direction.y), r.dz.push_back(cr.direction.z);
        }
  return r;
}

}  // namespace

bool partRays(Context& c, PartOutput& po) {
  const bool quick = c.opt.quick;
  const int size = quick ? 96 : 256, spp = quick ? 4 : 16, reps = quick ? 1 : 5;
  const Scene analytic = floorScene(size, spp);
  const Scene meshes = meshScene(analytic);
  Table t;
  t.title = "Rays per second";
  t.columns = {"what", "threads", "rays", "time s", "M rays/s", "hits"};
  bool ok = true;
  const int hw = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<int> thread_counts = {1};
  if (hw > 1) thread_counts.push_back(hw);

  // The tracer's whole pipeline.
  double tracer_all = 0, tracer_1 = 0;
  for (const auto* sc : {&analytic, &meshes}) {
    const std::string what = sc == &analytic ? "tracer render(): analytic sphere + box, shading and shadows"
                                             : "tracer render(): 19,800-triangle sphere + box through Embree, shading and shadows";
    for (int th : thread_counts) {
      RenderOptions o;
      o.threads = th;
      std::vector<double> ts;
      RenderResult r;
      uint64_t rays = 0;
      for (int k = 0; k < reps; ++k) {
        Diagnostics d;
        if (!render(*sc, o, r, d)) {
          c.diag.error("rays", "render failed");
          return false;
        }
        ts.push_back(r.stats.seconds);
        rays = r.stats.primary_rays + r.stats.shadow_rays;
      }
      const double sec = median(ts);
      t.rows.push_back({what, std::to_string(th), std::to_string(rays), fmtNum(sec, 3), fmtNum(static_cast<double>(rays) / sec / 1e6, 3),
                        std::to_string(r.stats.shaded_samples) + " shaded"});
      if (sc == &analytic) (th == 1 ? tracer_1 : tracer_all) = static_cast<double>(rays) / sec;
    }
  }

  // Bare loops, one thread, nearest hit only.
  const Rays rays = cameraRays(analytic, 2);
  const size_t n = rays.size();
  SphereGeom sg;
  sg.center = glm::vec3(0, 1, 0);
  sg.radius = 1.0f;
  sg.r2 = 1.0f;
  BoxGeom bg;
  bg.center = glm::vec3(0, -0.25f, 0);
  bg.half = glm::vec3(2.5f, 0.25f, 2.5f);
  size_t hits = 0;
  const double t_analytic = timeMedian(reps, [&] {
    hits = 0;
    for (size_t i = 0; i < n; ++i) {
      Ray ray{glm::vec3(rays.ox[i], rays.oy[i], rays.oz[i]), glm::vec3(rays.dx[i], rays.dy[i], rays.dz[i])};
      float tmax = std::numeric_limits<float>::infinity(), tt;
      glm::vec3 local;
      int axis;
      float sign;
      bool any = false;
      if (intersectSphere(sg, ray, 0.0f, tmax, tt, local)) tmax = tt, any = true;
      if (intersectBox(bg, ray, 0.0f, tmax, tt, local, axis, sign)) tmax = tt, any = true;
      hits += any;
    }
  }, 1);
  t.rows.push_back({"analytic floor: tracer/geometry.h sphere + box, nearest hit, scalar", "1", std::to_string(n), fmtNum(t_analytic, 3),
                    fmtNum(static_cast<double>(n) / t_analytic / 1e6, 3), std::to_string(hits)});

  MeshAccel accel;
  const std::string e = accel.build(meshes.meshes);
  if (!e.empty()) {
    c.diag.error("rays", "Embree: " + e);
    ok = false;
  } else {
    size_t h1 = 0;
    const double t1 = timeMedian(reps, [&] {
      h1 = 0;
      for (size_t i = 0; i < n; ++i) {
        Ray ray{glm::vec3(rays.ox[i], rays.oy[i], rays.oz[i]), glm::vec3(rays.dx[i], rays.dy[i], rays.dz[i])};
        MeshHit mh;
        h1 += accel.intersect(ray, 0.0f, std::numeric_limits<float>::infinity(), mh);
      }
    }, 1);
    t.rows.push_back({"Embree rtcIntersect1 (MeshAccel::intersect), same rays, 19,812 triangles", "1", std::to_string(n), fmtNum(t1, 3),
                      fmtNum(static_cast<double>(n) / t1 / 1e6, 3), std::to_string(h1)});
    size_t h16 = 0;
    const double t16 = timeMedian(reps, [&] {
      h16 = 0;
      alignas(64) int valid[16];
      alignas(64) float tout[16];
      for (size_t i = 0; i < n; i += 16) {
        const size_t m = std::min<size_t>(16, n - i);
        for (size_t k = 0; k < 16; ++k) valid[k] = k < m ? -1 : 0;
        if (m == 16) {
          h16 += static_cast<size_t>(accel.intersect16(valid, &rays.ox[i], &rays.oy[i], &rays.oz[i], &rays.dx[i], &rays.dy[i],
                                                       &rays.dz[i], std::numeric_limits<float>::infinity(), tout));
        } else {
          alignas(64) float b[6][16] = {};
          for (size_t k = 0; k < m; ++k) {
            b[0][k] = rays.ox[i + k], b[1][k] = rays.oy[i + k], b[2][k] = rays.oz[i + k];
            b[3][k] = rays.dx[i + k], b[4][k] = rays.dy[i + k], b[5][k] = rays.dz[i + k];
          }
          h16 += static_cast<size_t>(accel.intersect16(valid, b[0], b[1], b[2], b[3], b[4], b[5], std::numeric_limits<float>::infinity(), tout));
        }
      }
    }, 1);
    t.rows.push_back({"Embree rtcIntersect16 (MeshAccel::intersect16), same rays", "1", std::to_string(n), fmtNum(t16, 3),
                      fmtNum(static_cast<double>(n) / t16 / 1e6, 3), std::to_string(h16)});
    po.headlines.push_back("tracer " + fmtNum(tracer_1 / 1e6, 3) + " M rays/s (1 thread), " + fmtNum(tracer_all / 1e6, 3) + " (" +
                           std::to_string(thread_counts.back()) + " threads); bare analytic loop " +
                           fmtNum(static_cast<double>(n) / t_analytic / 1e6, 3) + "; Embree 1-wide " +
                           fmtNum(static_cast<double>(n) / t1 / 1e6, 3) + ", 16-wide " + fmtNum(static_cast<double>(n) / t16 / 1e6, 3));
  }
  t.notes = {"Image " + std::to_string(size) + "² at " + std::to_string(spp) + " spp for the tracer rows (rays = primary + shadow, time = "
             "rendering only, medians of " + std::to_string(reps) + " runs); the bare loops trace " + std::to_string(n) +
             " camera rays (2×2 jittered per pixel) with no shading.",
             "The tracer rows include shading (the float fast path of the Phong law, model/shading_fast.h) and shadow rays; compare with the floor rows for "
             "the cost that is not intersection."};
  po.tables.push_back(std::move(t));
  return ok;
}

}  // namespace p3ds::bench
