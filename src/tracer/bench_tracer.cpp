// bench_tracer: throughput figures for the note of issue 5 (not a test). Prints a table.
//   1. primary rays through the tracer's nearest-hit code: analytic sphere + box, and the same
//      shapes as Embree triangle meshes, against raw rtcIntersect1 on identical rays;
//   2. a whole render (shading, two point lights, hard shadows) on 1 and 2 threads;
//   3. `phong3ds swatch` 256² at 16 spp from process start to PNG on disk (N runs, median).
// Scene (reference/performance_floors.md): unit sphere resting on a 5×0.5×5 box, 40° camera,
// two point lights. Usage: bench_tracer [--rays-spp N] [--runs N] [--phong3ds PATH]
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "tracer/embree_accel.h"
#include "tracer/render.h"
#include "scene/mesh_shapes.h"
#include "tracer/simd.h"

extern char** environ;

namespace p3ds {
namespace {

Scene floorsScene(int spp) {
  Scene s;
  s.camera.eye = {0, 3, 6};
  s.camera.target = {0, 0.5f, 0};
  s.camera.fov_deg = 40;
  s.image.width = s.image.height = 512;
  s.image.spp = spp;
  s.ambient = glm::vec3(0.1f);
  s.shadows = true;
  LightDesc a, b;
  a.position = {-3, 4, 3};
  b.position = {3, 3, 2};
  b.color = glm::vec3(0.5f);
  s.lights = {a, b};
  Material m;
  m.diffuse = {0.1f, 0.55f, 0.1f};
  m.specular_level = 1.0f;
  m.glossiness = 0.3f;
  s.materials.push_back(m);
  ObjectDesc sphere, box;
  sphere.type = ObjectDesc::Type::Sphere;
  sphere.center = {0, 1, 0};
  sphere.material = 0;
  box.type = ObjectDesc::Type::Box;
  box.center = {0, -0.25f, 0};
  box.size = {5, 0.5f, 5};
  box.material = 0;
  s.objects = {sphere, box};
  return s;
}

Scene meshScene(int spp) {
  Scene s = floorsScene(spp);
  s.objects.clear();
  s.meshes = {uvSphereMesh({0, 1, 0}, 1.0f, 70, 140), boxMesh({0, -0.25f, 0}, {5, 0.5f, 5})};
  for (int i = 0; i < 2; ++i) {
    ObjectDesc o;
    o.type = ObjectDesc::Type::Mesh;
    o.mesh = i;
    s.objects.push_back(o);
  }
  return s;
}

// The analytic floor: the same sphere and axis-aligned box intersected 16 rays at a time in a
// structure-of-arrays loop that the compiler vectorises (the 99–141 M rays/s row of
// reference/performance_floors.md). Nearest t only: no hit record, no material.
P3DS_SIMD_CLONES uint64_t floorSoA(const std::vector<Ray>& rays, glm::vec3 eye, glm::vec3 sc, float sr, glm::vec3 bc, glm::vec3 bh) {
  constexpr int K = 16;
  uint64_t hits = 0;
  alignas(64) float dx[K], dy[K], dz[K], tbest[K];
  const float fx = eye.x - sc.x, fy = eye.y - sc.y, fz = eye.z - sc.z, ff = fx * fx + fy * fy + fz * fz - sr * sr;
  const float ox = eye.x - bc.x, oy = eye.y - bc.y, oz = eye.z - bc.z;
  for (size_t base = 0; base + K <= rays.size(); base += K) {
    for (int k = 0; k < K; ++k) {
      dx[k] = rays[base + static_cast<size_t>(k)].d.x;
      dy[k] = rays[base + static_cast<size_t>(k)].d.y;
      dz[k] = rays[base + static_cast<size_t>(k)].d.z;
    }
    // One loop per primitive, as the tracer's nearestPacket: a fused loop keeps too many values
    // live and spills (it ran 25 % slower than the tracer itself).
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

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace
}  // namespace p3ds

int main(int argc, char** argv) {
  using namespace p3ds;
  int rays_spp = 4, runs = 20, reps = 3;
  std::string exe;
#ifdef P3DS_PHONG3DS_EXE
  exe = P3DS_PHONG3DS_EXE;
#endif
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--rays-spp" && i + 1 < argc) rays_spp = std::max(1, std::atoi(argv[++i]));
    else if (a == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (a == "--reps" && i + 1 < argc) reps = std::max(1, std::atoi(argv[++i]));
    else if (a == "--phong3ds" && i + 1 < argc) exe = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_tracer [--rays-spp N] [--runs N] [--reps N] [--phong3ds PATH]\n");
      return 1;
    }
  }
  std::printf("bench_tracer: medians of %d repetitions; 512x512 at %d spp = %d rays per pass\n\n", reps, rays_spp,
              512 * 512 * rays_spp);
  std::printf("%-58s %10s %12s\n", "case", "ms", "M rays/s");

  const Scene analytic = floorsScene(rays_spp), meshes = meshScene(rays_spp);
  const std::vector<Ray> rays = cameraRays(analytic);
  auto rate = [&](const char* name, auto fn) {
    std::vector<double> t;
    uint64_t hits = 0;
    for (int r = 0; r < reps; ++r) {
      double s = 0;
      hits = fn(s);
      t.push_back(s);
    }
    const double m = median(t);
    std::printf("%-58s %10.2f %12.1f   (%llu hits)\n", name, m * 1e3, static_cast<double>(rays.size()) / m * 1e-6,
                static_cast<unsigned long long>(hits));
    return m;
  };
  const double fl = rate("floor: 16-wide SoA sphere+box loop (no hit record), 1 thread", [&](double& s) {
    const auto t0 = std::chrono::steady_clock::now();
    const uint64_t h = floorSoA(rays, analytic.camera.eye, {0, 1, 0}, 1.0f, {0, -0.25f, 0}, {2.5f, 0.25f, 2.5f});
    s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return h;
  });
  const double ta = rate("tracer, analytic sphere+box, 1 thread", [&](double& s) { return tracePrimaryRays(analytic, rays, 1, s); });
  std::printf("  (tracer/floor time ratio %.2f)\n", ta / fl);
  rate("tracer, analytic sphere+box, 2 threads", [&](double& s) { return tracePrimaryRays(analytic, rays, 2, s); });
  size_t tris = 0;
  for (const auto& m : meshes.meshes) tris += m.indices.size() / 3;
  const double tm = rate("tracer, Embree meshes (sphere+box), 1 thread",
                         [&](double& s) { return tracePrimaryRays(meshes, rays, 1, s); });
  MeshAccel raw;
  // The same one-sided faces as the tracer's, so both do the same work.
  if (std::string e = raw.build(meshes.meshes, oneSidedTriangles(meshes)); !e.empty()) {
    std::fprintf(stderr, "Embree: %s\n", e.c_str());
    return 2;
  }
  const double rm = rate("raw Embree rtcIntersect1, same meshes and rays, 1 thread", [&](double& s) {
    const auto t0 = std::chrono::steady_clock::now();
    const size_t h = raw.rawIntersect1(rays.data(), rays.size(), 1e30f);
    s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return static_cast<uint64_t>(h);
  });
  std::printf("  (%zu triangles; tracer/raw Embree time ratio %.2f)\n\n", tris, tm / rm);

  // Whole renders: shading + shadows.
  std::printf("%-58s %10s %12s\n", "render 512x512 at 16 spp, 2 point lights, shadows", "ms", "M samples/s");
  for (int threads : {1, 2}) {
    Scene s = floorsScene(16);
    std::vector<double> t;
    for (int r = 0; r < reps; ++r) {
      RenderOptions o;
      o.threads = threads;
      RenderResult res;
      Diagnostics d;
      render(s, o, res, d);
      t.push_back(res.stats.seconds);
    }
    const double m = median(t);
    std::printf("%-58s %10.2f %12.1f\n", (std::string("analytic, ") + std::to_string(threads) + " thread(s)").c_str(),
                m * 1e3, 512.0 * 512.0 * 16.0 / m * 1e-6);
  }

  if (exe.empty() || !std::filesystem::exists(exe)) {
    std::printf("\nswatch timing skipped: phong3ds not found (--phong3ds PATH)\n");
    return 0;
  }
  const std::string out = (std::filesystem::temp_directory_path() / ("bench_swatch_" + std::to_string(::getpid()) + ".png")).string();
  std::vector<std::string> args = {exe, "swatch", "--params", "specular_level=1,glossiness=0.3", "--size", "256",
                                   "--spp", "16", "-o", out};
  std::vector<char*> cargs;
  for (auto& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  std::vector<double> wall;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    pid_t pid = 0;
    if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, cargs.data(), environ) != 0) {
      std::fprintf(stderr, "cannot run %s\n", exe.c_str());
      return 2;
    }
    int st = 0;
    waitpid(pid, &st, 0);
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
      std::fprintf(stderr, "phong3ds swatch failed\n");
      return 2;
    }
  }
  std::filesystem::remove(out);
  std::printf("\nphong3ds swatch --params 'specular_level=1,glossiness=0.3' --size 256 --spp 16 -o x.png\n");
  std::printf("  process start to PNG on disk, %d runs: median %.1f ms, min %.1f ms (target <= 30 ms)\n", runs,
              median(wall) * 1e3, *std::min_element(wall.begin(), wall.end()) * 1e3);
  return 0;
}
