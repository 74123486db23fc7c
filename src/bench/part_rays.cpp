// Part "rays": rays per second of the tracer (its whole pipeline, and its nearest-hit code
// alone), against the floors: bare analytic intersection loops and Embree called directly on
// the same meshes (bench/ray_baselines.h); and a swatch from process start to PNG on disk.
//
// Scene: a unit sphere on a 5 × 0.5 × 5 box, two point lights, a 40° camera, hard shadows; as
// triangle meshes (a 100 × 100 UV sphere and a box) for the Embree rows. The nearest-hit rows
// trace the same camera rays (the tracer's own stratified 2×2 pattern per pixel) and find the
// nearest hit only; the tracer's render() rows count primary + shadow rays over its render time
// and include shading, so they are the pipeline's rate, not the intersector's.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "bench/parts.h"
#include "bench/ray_baselines.h"
#include "bench/scenes.h"
#include "core/parallel.h"
#include "scene/mesh_shapes.h"
#include "tracer/embree_accel.h"
#include "tracer/geometry.h"
#include "tracer/render.h"
#include "tracer/simd.h"

namespace p3ds::bench {

namespace {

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
  s.meshes = {uvSphereMesh(glm::vec3(0, 1, 0), 1.0f, 100, 100),
              boxMesh(glm::vec3(0, -0.25f, 0), glm::vec3(5, 0.5f, 5))};
  for (int i = 0; i < 2; ++i) {
    ObjectDesc o;
    o.type = ObjectDesc::Type::Mesh;
    o.mesh = i;
    s.objects.push_back(o);
  }
  return s;
}

// Rays in structure-of-arrays form, for the 16-wide loops.
struct Rays {
  std::vector<float> ox, oy, oz, dx, dy, dz;
  size_t size() const { return ox.size(); }
};

Rays soa(const std::vector<Ray>& rays) {
  Rays r;
  for (const Ray& ray : rays) {
    r.ox.push_back(ray.o.x), r.oy.push_back(ray.o.y), r.oz.push_back(ray.o.z);
    r.dx.push_back(ray.d.x), r.dy.push_back(ray.d.y), r.dz.push_back(ray.d.z);
  }
  return r;
}

// The analytic floor: the sphere and the axis-aligned box intersected 16 rays at a time in
// structure-of-arrays loops the compiler vectorises, one loop per primitive as the tracer's
// nearestPacket (a fused loop keeps too many values live and spills). Nearest t only: no hit
// record, no material. Rays from one origin, `eye`.
P3DS_SIMD_CLONES uint64_t floorSoA(const Rays& rays, glm::vec3 eye, glm::vec3 sc, float sr, glm::vec3 bc,
                                   glm::vec3 bh) {
  constexpr int K = 16;
  uint64_t hits = 0;
  alignas(64) float tbest[K];
  const float fx = eye.x - sc.x, fy = eye.y - sc.y, fz = eye.z - sc.z,
              ff = fx * fx + fy * fy + fz * fz - sr * sr;
  const float ox = eye.x - bc.x, oy = eye.y - bc.y, oz = eye.z - bc.z;
  for (size_t base = 0; base + K <= rays.size(); base += K) {
    const float* dx = &rays.dx[base];
    const float* dy = &rays.dy[base];
    const float* dz = &rays.dz[base];
    for (int k = 0; k < K; ++k) {
      const float b = fx * dx[k] + fy * dy[k] + fz * dz[k];
      const float gx = fx - b * dx[k], gy = fy - b * dy[k], gz = fz - b * dz[k];
      const float disc = sr * sr - (gx * gx + gy * gy + gz * gz);
      const float sq = std::sqrt(std::max(disc, 0.0f));
      const float q = b > 0.0f ? -b - sq : -b + sq;
      const float t0 = ff / q;
      tbest[k] = ((disc >= 0.0f) & (t0 > 0.0f)) ? t0 : 1e30f;  // & : no branch, the loop vectorises
    }
    for (int k = 0; k < K; ++k) {
      const float ix = 1.0f / dx[k], iy = 1.0f / dy[k], iz = 1.0f / dz[k];
      const float ax = (-bh.x - ox) * ix, bx = (bh.x - ox) * ix;
      const float ay = (-bh.y - oy) * iy, by = (bh.y - oy) * iy;
      const float az = (-bh.z - oz) * iz, bz = (bh.z - oz) * iz;
      const float tn = std::max(std::max(std::min(ax, bx), std::min(ay, by)), std::min(az, bz));
      const float tf = std::min(std::min(std::max(ax, bx), std::max(ay, by)), std::max(az, bz));
      const float tb = ((tn <= tf) & (tn > 0.0f)) ? tn : 1e30f;
      tbest[k] = std::min(tbest[k], tb);
    }
    for (int k = 0; k < K; ++k) hits += tbest[k] < 1e30f ? 1u : 0u;
  }
  return hits;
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
  const int hw = resolveThreads(0);
  std::vector<int> thread_counts = {1};
  if (hw > 1) thread_counts.push_back(hw);

  // The tracer's whole pipeline.
  double tracer_all = 0, tracer_1 = 0;
  for (const auto* sc : {&analytic, &meshes}) {
    const std::string what =
        sc == &analytic ? "tracer render(): analytic sphere + box, shading and shadows"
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
      t.rows.push_back({what, std::to_string(th), std::to_string(rays), fmtNum(sec, 3),
                        fmtNum(static_cast<double>(rays) / sec / 1e6, 3),
                        std::to_string(r.stats.shaded_samples) + " shaded"});
      if (sc == &analytic) (th == 1 ? tracer_1 : tracer_all) = static_cast<double>(rays) / sec;
    }
  }

  // Nearest hit only, on the same camera rays: the tracer's packet code, the bare loops, Embree.
  Scene ray_scene = analytic;
  ray_scene.image.spp = 4;
  const std::vector<Ray> aos = tracerCameraRays(ray_scene, kDefaultSeed);
  const Rays rays = soa(aos);
  const size_t n = rays.size();
  auto row = [&](const std::string& what, int threads, double sec, uint64_t hits) {
    t.rows.push_back({what, std::to_string(threads), std::to_string(n), fmtNum(sec, 3),
                      fmtNum(static_cast<double>(n) / sec / 1e6, 3), std::to_string(hits)});
    return static_cast<double>(n) / sec;
  };
  // The tracer's nearest-hit code, timed inside (preparation excluded).
  auto tracerRate = [&](const Scene& sc, int threads, uint64_t& hits) {
    std::vector<double> ts;
    for (int k = 0; k < reps; ++k) {
      double sec = 0;
      hits = tracePrimaryRays(sc, aos, threads, sec);
      ts.push_back(sec);
    }
    return median(ts);
  };
  uint64_t hits_t = 0;
  double near_1 = 0, near_all = 0;
  for (int th : thread_counts) {
    const double sec = tracerRate(analytic, th, hits_t);
    (th == 1 ? near_1 : near_all) =
        row("tracer nearest hit (tracer/packet.h): analytic sphere + box, no shading", th, sec, hits_t);
  }
  if (hits_t == UINT64_MAX) {
    c.diag.error("rays", "the analytic scene cannot be prepared");
    return false;
  }

  uint64_t hits_soa = 0;
  const double t_soa = timeMedian(
      reps,
      [&] {
        hits_soa = floorSoA(rays, analytic.camera.eye, {0, 1, 0}, 1.0f, {0, -0.25f, 0}, {2.5f, 0.25f, 2.5f});
      },
      1);
  const double floor_soa =
      row("analytic floor: 16-wide SoA loops, one per primitive, nearest t only", 1, t_soa, hits_soa);

  SphereGeom sg;
  sg.center = glm::vec3(0, 1, 0);
  sg.radius = 1.0f;
  sg.r2 = 1.0f;
  BoxGeom bg;
  bg.center = glm::vec3(0, -0.25f, 0);
  bg.half = glm::vec3(2.5f, 0.25f, 2.5f);
  uint64_t hits = 0;
  const double t_analytic = timeMedian(
      reps,
      [&] {
        hits = 0;
        for (const Ray& ray : aos) {
          float tmax = std::numeric_limits<float>::infinity(), tt;
          glm::vec3 local;
          int axis;
          float sign;
          bool any = false;
          if (intersectSphere(sg, ray, 0.0f, tmax, tt, local)) tmax = tt, any = true;
          if (intersectBox(bg, ray, 0.0f, tmax, tt, local, axis, sign)) tmax = tt, any = true;
          hits += any;
        }
      },
      1);
  row("analytic floor: tracer/geometry.h sphere + box, nearest hit, scalar", 1, t_analytic, hits);

  // Embree: the tracer's nearest-hit code, MeshAccel::intersect, and Embree's own calls on the
  // same scene (the same one-sided faces as the tracer's, so all do the same work).
  uint64_t hits_m = 0;
  const double t_mesh = tracerRate(meshes, 1, hits_m);
  if (hits_m == UINT64_MAX) {
    c.diag.error("rays", "the mesh scene cannot be prepared (Embree)");
    return false;
  }
  const double near_mesh =
      row("tracer nearest hit (tracer/packet.h): the meshes through Embree", 1, t_mesh, hits_m);
  const auto one_sided = oneSidedTriangles(meshes);
  MeshAccel accel;
  RawEmbree raw;
  std::string e = accel.build(meshes.meshes, one_sided);
  if (e.empty()) e = raw.build(meshes.meshes, one_sided);
  if (!e.empty()) {
    c.diag.error("rays", "Embree: " + e);
    ok = false;
  } else {
    uint64_t h1 = 0;
    const double t1 = timeMedian(
        reps,
        [&] {
          h1 = 0;
          for (const Ray& ray : aos) {
            MeshHit mh;
            h1 += accel.intersect(ray, 0.0f, std::numeric_limits<float>::infinity(), mh);
          }
        },
        1);
    row("MeshAccel::intersect (rtcIntersect1 + the hit record), same rays, 19,812 triangles", 1, t1, h1);
    uint64_t hr = 0;
    const double tr = timeMedian(
        reps, [&] { hr = raw.intersect1(aos.data(), aos.size(), std::numeric_limits<float>::infinity()); },
        1);
    const double raw1 = row("raw Embree rtcIntersect1, same scene and rays", 1, tr, hr);
    uint64_t h16 = 0;
    const double t16 = timeMedian(
        reps,
        [&] {
          h16 = 0;
          alignas(64) int valid[16];
          alignas(64) float tout[16];
          for (size_t i = 0; i < n; i += 16) {
            const size_t m = std::min<size_t>(16, n - i);
            for (size_t k = 0; k < 16; ++k) valid[k] = k < m ? -1 : 0;
            if (m == 16) {
              h16 += static_cast<uint64_t>(raw.intersect16(valid, &rays.ox[i], &rays.oy[i], &rays.oz[i],
                                                           &rays.dx[i], &rays.dy[i], &rays.dz[i],
                                                           std::numeric_limits<float>::infinity(), tout));
            } else {
              alignas(64) float b[6][16] = {};
              for (size_t k = 0; k < m; ++k) {
                b[0][k] = rays.ox[i + k], b[1][k] = rays.oy[i + k], b[2][k] = rays.oz[i + k];
                b[3][k] = rays.dx[i + k], b[4][k] = rays.dy[i + k], b[5][k] = rays.dz[i + k];
              }
              h16 += static_cast<uint64_t>(raw.intersect16(valid, b[0], b[1], b[2], b[3], b[4], b[5],
                                                           std::numeric_limits<float>::infinity(), tout));
            }
          }
        },
        1);
    const double raw16 = row("raw Embree rtcIntersect16, same scene and rays", 1, t16, h16);
    po.headlines.push_back(
        "tracer " + fmtNum(tracer_1 / 1e6, 3) + " M rays/s (1 thread), " + fmtNum(tracer_all / 1e6, 3) +
        " (" + std::to_string(thread_counts.back()) + " threads); nearest hit " + fmtNum(near_1 / 1e6, 3) +
        " (" + fmtNum(near_all / 1e6, 3) + "), " + fmtNum(floor_soa / near_1, 3) +
        "× the time of the SoA floor " + fmtNum(floor_soa / 1e6, 3) + "; meshes " +
        fmtNum(near_mesh / 1e6, 3) + ", " + fmtNum(raw1 / near_mesh, 3) + "× the time of raw rtcIntersect1 " +
        fmtNum(raw1 / 1e6, 3) + " (16-wide " + fmtNum(raw16 / 1e6, 3) + ")");
  }
  t.notes = {"Image " + std::to_string(size) + "² at " + std::to_string(spp) +
                 " spp for the render() rows (rays = primary + shadow, time = "
                 "rendering only, medians of " +
                 std::to_string(reps) + " runs); the nearest-hit rows trace " + std::to_string(n) +
                 " camera rays (the tracer's 2×2 jittered pattern per pixel) with no shading.",
             "The render() rows include shading (the float fast path of the Phong law, model/shading_fast.h) "
             "and shadow rays; compare with the "
             "nearest-hit and floor rows for the cost that is not intersection."};
  po.tables.push_back(std::move(t));

  // A swatch from process start to PNG on disk: this program, as a user runs it.
  const std::filesystem::path png = c.tmp / "rays_swatch.png";
  const std::vector<std::string> argv = {selfExe().string(),
                                         "swatch",
                                         "--params",
                                         "specular_level=1,glossiness=0.3",
                                         "--size",
                                         "256",
                                         "--spp",
                                         "16",
                                         "-o",
                                         png.string()};
  std::vector<double> wall;
  for (int k = 0; k < (quick ? 5 : 30); ++k) {
    const ProcessRun pr = runProcess(argv);
    if (pr.status != 0) {
      c.diag.error("rays", "phong3ds swatch failed (status " + std::to_string(pr.status) + ")");
      return false;
    }
    wall.push_back(pr.seconds);
  }
  Table sw;
  sw.title = "Swatch, process start to PNG on disk";
  sw.columns = {"command", "runs", "median ms", "min ms"};
  sw.rows.push_back(
      {"phong3ds swatch --params 'specular_level=1,glossiness=0.3' --size 256 --spp 16 -o x.png",
       std::to_string(wall.size()), fmtNum(median(wall) * 1e3, 3),
       fmtNum(*std::min_element(wall.begin(), wall.end()) * 1e3, 3)});
  po.headlines.push_back("swatch 256² at 16 spp, start to PNG: median " + fmtNum(median(wall) * 1e3, 3) +
                         " ms");
  po.tables.push_back(std::move(sw));
  return ok;
}

}  // namespace p3ds::bench
