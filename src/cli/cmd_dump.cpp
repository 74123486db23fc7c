// phong3ds dump IN.3ds [--json] [--materials] [-v] [-q]   (docs/CLI.md)
//
// What a .3ds / .mli file holds: its materials (raw fields under their chunk names, next to the
// canonical Phong values of import/material.h under the key names of extras.phong, docs/GLTF.md
// §3), its
// objects with counts, lights, cameras, the writer (from KFHDR) and the reader's diagnostics.
// Exit 0 when the file was read (even with diagnostics: they are part of the dump), 2 with one
// line naming the file when it is not a 3DS file at all or cannot be read, 1 on usage errors.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/command.h"
#include "core/diag.h"
#include "import/material.h"
#include "model/material.h"
#include "model/shading.h"
#include "reader/reader.h"
#include "schema/phong_json.h"
#include "schema/raw_json.h"

namespace p3ds::cli {
namespace {

using nlohmann::json;

constexpr const char* kHelp =
    "usage: phong3ds dump IN.3ds [--json] [--materials] [-v] [-q]\n"
    "\n"
    "Prints what a .3ds or .mli file holds: its materials (every raw field under its chunk name,\n"
    "and the canonical Phong values that phong3ds uses, under the key names of glTF\n"
    "extras.phong), its objects with their counts, lights, cameras, the program that wrote it\n"
    "(from the keyframer header) and every diagnostic of the reader.\n"
    "\n"
    "  --json       machine-readable JSON on stdout instead of text\n"
    "  --materials  read the materials only (meshes, lights, cameras and the keyframer are\n"
    "               skipped by their chunk lengths, not decoded)\n"
    "  -v           one line of statistics on stderr (bytes, counts, read time)\n"
    "  -q           nothing on stderr but a fatal error\n"
    "  --help       this text\n"
    "\n"
    "exit codes: 0 read (diagnostics are listed in the dump), 1 usage error,\n"
    "            2 not a 3DS/MLI file or unreadable\n";

// Every JSON text goes through here: strings are valid UTF-8 already (jsonText), and the replace
// handler is the second line of defence (a name from materialToJson, say).
std::string dumpJ(const json& j, int indent = -1) {
  return j.dump(indent, ' ', false, json::error_handler_t::replace);
}

const char* severityName(Severity s) {
  switch (s) {
    case Severity::Info:
      return "info";
    case Severity::Warning:
      return "warning";
    case Severity::Error:
      return "error";
  }
  return "error";
}

json diagnosticsJson(const Diagnostics& d) {
  json a = json::array();
  for (const auto& x : d.items()) {
    json e = {{"severity", severityName(x.severity)},
              {"where", jsonText(x.where)},
              {"message", jsonText(x.message)}};
    if (x.offset) e["offset"] = *x.offset;
    a.push_back(e);
  }
  return a;
}

// "KEY: value" lines of a JSON object, values compact, appended to `out`.
void appendObjectLines(std::string& out, const json& j, const char* indent) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    out += indent;
    out += it.key();
    out += ": ";
    out += dumpJ(it.value());
    out += '\n';
  }
}

// The text of material i: its header line, raw fields and canonical values.
std::string materialText(size_t i, const raw::Material& m, const Material& canon) {
  std::string t =
      "  [" + std::to_string(i) + "] \"" + m.name.value_or("") + "\" @" + hexOffset(m.offset) + "\n";
  t += "    raw:\n";
  json rj = rawMaterialToJson(m);
  rj.erase("MAT_NAME");
  appendObjectLines(t, rj, "      ");
  t += "    canonical (extras.phong):\n";
  appendObjectLines(t, materialToJson(canon), "      ");
  return t;
}

// Every material's text in file order, written at once (one write instead of a printf per line).
void printMaterials(const std::vector<raw::Material>& raw, const std::vector<Material>& canon) {
  std::vector<std::string> text(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) text[i] = materialText(i, raw[i], canon[i]);
  std::string all;
  size_t n = 0;
  for (const auto& t : text) n += t.size();
  all.reserve(n);
  for (const auto& t : text) all += t;
  std::fwrite(all.data(), 1, all.size(), stdout);
}

// The keyframer, one node per line and one line per track with its keys.
void printKeyframer(const json& kf) {
  std::printf("\nkeyframer:");
  if (kf.contains("KFSEG")) std::printf(" segment %s", dumpJ(kf["KFSEG"]).c_str());
  if (kf.contains("KFCURTIME")) std::printf(", current frame %s", dumpJ(kf["KFCURTIME"]).c_str());
  std::printf(", %zu node(s)\n", kf["nodes"].size());
  size_t i = 0;
  for (const json& n : kf["nodes"]) {
    std::printf("  [%zu] %s @%s", i++, n["tag"].get<std::string>().c_str(),
                hexOffset(n["offset"].get<uint64_t>()).c_str());
    for (const char* k : {"NODE_ID", "NODE_HDR", "INSTANCE_NAME", "PIVOT", "BOUNDBOX", "MORPH_SMOOTH"})
      if (n.contains(k)) std::printf(", %s %s", k, dumpJ(n[k]).c_str());
    std::printf("\n");
    for (const auto& [k, v] : n.items()) {
      if (k.size() < 10 || k.compare(k.size() - 10, 10, "_TRACK_TAG") != 0) continue;
      std::printf("    %s flags %s, %zu of %s key(s): %s\n", k.c_str(), dumpJ(v["flags"]).c_str(),
                  v["keys"].size(), dumpJ(v["key_count"]).c_str(), dumpJ(v["keys"]).c_str());
    }
  }
}

int run(const std::vector<std::string>& args) {
  bool as_json = false, materials_only = false, verbose = false, quiet = false;
  std::string input;
  for (const auto& a : args) {
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return kExitOk;
    }
    if (a == "--json")
      as_json = true;
    else if (a == "--materials")
      materials_only = true;
    else if (a == "-v" || a == "--verbose")
      verbose = true;
    else if (a == "-q" || a == "--quiet")
      quiet = true;
    else if (a.size() > 1 && a[0] == '-')
      return usageError("phong3ds dump", "unknown option '" + a + "'");
    else if (!input.empty())
      return usageError("phong3ds dump", "one input file only ('" + input + "' and '" + a + "')");
    else
      input = a;
  }
  if (input.empty()) return usageError("phong3ds dump", "missing input file");
  if (verbose && quiet) return usageError("phong3ds dump", "-v and -q exclude each other");

  const auto t0 = std::chrono::steady_clock::now();
  ReadResult r = read3dsFile(input, materials_only ? ReadOptions::materialsOnly() : ReadOptions{});
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!r.ok) {
    // One line naming the file and what is wrong.
    std::string line =
        r.diagnostics.items().empty() ? input + ": not a 3DS file" : r.diagnostics.items().front().str();
    std::fprintf(stderr, "phong3ds dump: %s\n", line.c_str());
    return kExitBadInput;
  }
  const raw::File& f = r.file;

  // Canonical materials; the mapping's warnings join the reader's diagnostics.
  Diagnostics mapping_diag(input);
  std::vector<Material> canon;
  canon.reserve(f.materials.size());
  for (const auto& m : f.materials) canon.push_back(mapMaterial(m, mapping_diag));
  Diagnostics all = r.diagnostics;
  all.append(mapping_diag);

  json summary = rawFileSummaryToJson(f);
  json objects = json::array(), lights = json::array(), cameras = json::array();
  for (auto& o : summary["objects"]) {
    if (o.contains("light"))
      lights.push_back(o);
    else if (o.contains("camera"))
      cameras.push_back(o);
    else
      objects.push_back(o);
  }

  if (as_json) {
    json out = json::object();
    out["file"] = jsonText(input);
    for (const char* k : {"root", "size", "M3D_VERSION", "MESH_VERSION", "MASTER_SCALE", "AMBIENT_LIGHT",
                          "KFHDR", "KFDATA", "writer"})
      if (summary.contains(k)) out[k] = summary[k];
    if (materials_only) out.erase("writer");  // the keyframer header was not read
    out["read"] = materials_only ? "materials" : "all";
    json mats = json::array();
    for (size_t i = 0; i < f.materials.size(); ++i) {
      mats.push_back({{"name", jsonText(f.materials[i].name.value_or(""))},
                      {"offset", f.materials[i].offset},
                      {"source_3ds", rawMaterialToJson(f.materials[i])},
                      {"phong", materialToJson(canon[i])}});
    }
    out["materials"] = mats;
    if (!materials_only) {
      out["objects"] = objects;
      out["lights"] = lights;
      out["cameras"] = cameras;
    }
    out["diagnostics"] = diagnosticsJson(all);
    std::printf("%s\n", dumpJ(out, 2).c_str());
  } else {
    std::printf("file: %s (%llu bytes, root %s)\n", input.c_str(), static_cast<unsigned long long>(f.size),
                chunkName(f.root_id).c_str());
    if (materials_only)
      std::printf("writer: not read (--materials skips the keyframer)");
    else
      std::printf("writer: %s", writerHint(f).c_str());
    if (f.keyframer)
      std::printf(" (KFHDR revision %d, name \"%s\")", f.keyframer->revision, f.keyframer->name.c_str());
    std::printf("\n");
    if (f.m3d_version) std::printf("M3D_VERSION: %u\n", *f.m3d_version);
    if (f.mesh_version) std::printf("MESH_VERSION: %u\n", *f.mesh_version);
    if (f.master_scale) std::printf("MASTER_SCALE: %g\n", static_cast<double>(*f.master_scale));
    if (f.ambient_light) std::printf("AMBIENT_LIGHT: %s\n", dumpJ(rawColorToJson(*f.ambient_light)).c_str());
    std::printf("\nmaterials: %zu\n", f.materials.size());
    printMaterials(f.materials, canon);
    if (!materials_only) {
      std::printf("\nobjects: %zu\n", objects.size());
      for (const auto& o : objects) {
        std::printf("  \"%s\"", o["name"].get<std::string>().c_str());
        if (o.contains("mesh")) {
          const json& me = o["mesh"];
          std::printf(": %s points, %s faces, %s uvs, %s smoothing entries, %zu material group(s)",
                      dumpJ(me["points"]).c_str(), dumpJ(me["faces"]).c_str(), dumpJ(me["uvs"]).c_str(),
                      dumpJ(me["smoothing"]).c_str(), me["groups"].size());
          for (const auto& g : me["groups"])
            std::printf(" [\"%s\": %s]", g["material"].get<std::string>().c_str(), dumpJ(g["faces"]).c_str());
          if (me.contains("MESH_MATRIX")) std::printf(", MESH_MATRIX");
        }
        if (o.contains("flags")) std::printf(", flags %s", dumpJ(o["flags"]).c_str());
        std::printf("\n");
      }
      std::printf("\nlights: %zu\n", lights.size());
      for (const auto& o : lights)
        std::printf("  \"%s\": %s\n", o["name"].get<std::string>().c_str(), dumpJ(o["light"]).c_str());
      std::printf("\ncameras: %zu\n", cameras.size());
      for (const auto& o : cameras)
        std::printf("  \"%s\": %s\n", o["name"].get<std::string>().c_str(), dumpJ(o["camera"]).c_str());
      if (summary.contains("KFDATA")) printKeyframer(summary["KFDATA"]);
    }
    std::printf("\ndiagnostics: %zu\n", all.items().size());
    for (const auto& d : all.items()) std::printf("  %s\n", d.str().c_str());
  }
  if (verbose)
    std::fprintf(
        stderr,
        "phong3ds dump: %s: %llu bytes, %zu materials, %zu objects, %zu diagnostics, read in %.2f ms\n",
        input.c_str(), static_cast<unsigned long long>(f.size), f.materials.size(), f.objects.size(),
        all.items().size(), ms);
  (void)quiet;  // nothing else goes to stderr
  return kExitOk;
}

const Registrar kDump{Command{
    "dump", "print a .3ds/.mli file's materials (raw and canonical), objects, lights, cameras, writer", run}};

}  // namespace
}  // namespace p3ds::cli
