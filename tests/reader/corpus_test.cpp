// Differential test over ../shared/corpus against lib3ds 1.3's readings (corpus/peers/*.lib3ds.json),
// and phong3ds dump on every corpus file. Skipped (with a message) when the corpus is absent.
//
// lib3ds is a witness, not the truth (docs/FORMAT_3DS.md). We require agreement on every
// field it reads correctly: colours (to 1/255: it stores floats made from the same bytes),
// integer percentages, flags, shading, wire size, map names and map parameters. Materials are
// matched by name (lib3ds sorts them by name; duplicates stay, so a lib3ds entry must agree
// with one of our same-named materials). Where lib3ds is known to be wrong, kKnownLib3dsWrong
// lists the case with our value, and the test checks that both readings are what we expect.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "fixtures.h"
#include "import/material.h"

namespace p3ds::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kCorpus = P3DS_CORPUS_DIR;

std::vector<fs::path> corpusFiles() {
  std::vector<fs::path> v;
  std::error_code ec;
  if (!fs::is_directory(kCorpus / "peers", ec)) return v;
  for (auto it = fs::recursive_directory_iterator(kCorpus, ec); it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (ec) break;
    if (!it->is_regular_file()) continue;
    const fs::path rel = fs::relative(it->path(), kCorpus);
    if (*rel.begin() == "peers") continue;
    std::string ext = it->path().extension().string();
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".3ds" || it->path().filename() == "testFormatDetection") v.push_back(rel);
  }
  std::sort(v.begin(), v.end());
  return v;
}

fs::path peerJson(const fs::path& rel, const char* peer) {
  std::string s = rel.generic_string();
  std::string key;
  for (char c : s) key += c == '/' ? std::string("__") : std::string(1, c);
  return kCorpus / "peers" / (key + "." + peer + ".json");
}

// A field where lib3ds 1.3 is known to read something else than the file says.
struct KnownWrong {
  const char* file;      // corpus-relative path
  const char* material;  // material name
  const char* field;     // lib3ds JSON key
  double ours;           // our value (fraction), checked
  const char* why;
};

// lib3ds' int_percentage_read accepts only INT_PERCENTAGE (0x0030): a FLOAT_PERCENTAGE (0x0031,
// a fraction) is ignored and the field keeps lib3ds' default (§1.4; measured there: a float
// transparency 0.25 reads back as 0, a float shininess 0.4 as 0.1 — our reading of exactly
// those bytes is tested in material_test.cpp, ReaderPercent.FloatPercentageIsAFraction).
// Every corpus material that stores a float percentage must be listed here with our value;
// the test fails on one that is seen and not listed, or listed and not seen.
// The corpus holds none today: a chunk scan of its 36 files finds 535 INT_PERCENTAGE and no
// FLOAT_PERCENTAGE sub-chunks, so the list is empty and lib3ds agrees with us everywhere else.
const std::vector<KnownWrong> kKnownLib3dsWrong = {};

struct Compare {
  std::vector<std::string> mismatches;
  std::vector<std::string> float_percent_cases;  // "file|material|field|value"
  int checked = 0;

  void num(const std::string& what, double ours, double theirs, double tol) {
    ++checked;
    if (!(std::fabs(ours - theirs) <= tol)) {
      std::ostringstream o;
      o << what << ": ours " << ours << ", lib3ds " << theirs;
      mismatches.push_back(o.str());
    }
  }
};

void comparePercent(Compare& c, const std::string& file, const raw::Material& m, const json& lm,
                    const char* key, const std::optional<raw::Percent>& p) {
  if (!p || !lm.contains(key)) return;
  if (p->kind == raw::Percent::Kind::Float) {
    c.float_percent_cases.push_back(file + "|" + m.name.value_or("") + "|" + key + "|" +
                                    std::to_string(p->fraction()));
    return;
  }
  c.num(file + " " + m.name.value_or("") + " " + key, p->fraction(), lm[key].get<double>(), 1e-5);
}

void compareColor(Compare& c, const std::string& what, const std::optional<raw::ColorChunk>& col,
                  const json& lc) {
  if (!col || !lc.is_array()) return;
  auto r = resolvedColor(*col);
  if (!r) return;
  for (size_t i = 0; i < 3; ++i)
    c.num(what + "[" + std::to_string(i) + "]", (*r)[i], lc[i].get<double>(), 1.0 / 255.0 + 1e-6);
}

void compareFlag(Compare& c, const std::string& what, bool ours, const json& lm, const char* key) {
  if (lm.contains(key)) c.num(what + " " + key, ours ? 1 : 0, lm[key].get<double>() != 0 ? 1 : 0, 0);
}

const std::map<std::string, std::pair<raw::MapSlot, bool>> kLibMaps = {
    {"texture1", {raw::MapSlot::Texture1, false}},
    {"texture2", {raw::MapSlot::Texture2, false}},
    {"opacity", {raw::MapSlot::Opacity, false}},
    {"bump", {raw::MapSlot::Bump, false}},
    {"specular", {raw::MapSlot::Specular, false}},
    {"shininess", {raw::MapSlot::Shininess, false}},
    {"self_illum", {raw::MapSlot::SelfIllum, false}},
    {"reflection", {raw::MapSlot::Reflection, false}},
    {"texture1_mask", {raw::MapSlot::Texture1, true}},
    {"texture2_mask", {raw::MapSlot::Texture2, true}},
    {"opacity_mask", {raw::MapSlot::Opacity, true}},
    {"bump_mask", {raw::MapSlot::Bump, true}},
    {"specular_mask", {raw::MapSlot::Specular, true}},
    {"shininess_mask", {raw::MapSlot::Shininess, true}},
    {"self_illum_mask", {raw::MapSlot::SelfIllum, true}},
    {"reflection_mask", {raw::MapSlot::Reflection, true}},
};

void compareMaterial(Compare& c, const std::string& file, const raw::Material& m, const json& lm) {
  const std::string w = file + " " + m.name.value_or("");
  compareColor(c, w + " ambient", m.ambient, lm["ambient"]);
  compareColor(c, w + " diffuse", m.diffuse, lm["diffuse"]);
  compareColor(c, w + " specular", m.specular, lm["specular"]);
  comparePercent(c, file, m, lm, "shininess", m.shininess);
  comparePercent(c, file, m, lm, "shin_strength", m.shin2pct);
  comparePercent(c, file, m, lm, "transparency", m.transparency);
  comparePercent(c, file, m, lm, "falloff", m.xpfall);
  comparePercent(c, file, m, lm, "blur", m.refblur);
  comparePercent(c, file, m, lm, "self_ilpct", m.self_ilpct);
  compareFlag(c, w, m.use_xpfall, lm, "use_falloff");
  compareFlag(c, w, m.additive, lm, "additive");
  compareFlag(c, w, m.use_refblur, lm, "use_blur");
  compareFlag(c, w, m.phongsoft, lm, "soften");
  compareFlag(c, w, m.self_illum, lm, "self_illum");
  compareFlag(c, w, m.two_side, lm, "two_sided");
  compareFlag(c, w, m.facemap, lm, "face_map");
  compareFlag(c, w, m.decal, lm, "map_decal");
  compareFlag(c, w, m.wire, lm, "use_wire");
  if (m.wire_size) c.num(w + " wire_size", *m.wire_size, lm["wire_size"].get<double>(), 1e-6);
  if (m.shading) c.num(w + " shading", *m.shading, lm["shading"].get<double>(), 0);
  // Maps: every map lib3ds reports must be ours with the same parameters, and vice versa.
  const json& lmaps = lm["maps"];
  for (const auto& [key, slot] : kLibMaps) {
    const auto& ours = slot.second ? m.mask(slot.first) : m.map(slot.first);
    const bool in_lib = lmaps.contains(key);
    // lib3ds reports a map only when it has a name.
    const bool in_ours = ours && ours->file && !ours->file->empty();
    c.num(w + " map " + key + " present", in_ours, in_lib, 0);
    if (!in_lib || !in_ours) continue;
    const json& l = lmaps[key];
    const std::string mw = w + " map " + key;
    ++c.checked;
    if (l["name"] != *ours->file)
      c.mismatches.push_back(mw + " name: ours " + *ours->file + ", lib3ds " + l["name"].get<std::string>());
    if (ours->amount) {
      if (ours->amount->kind == raw::Percent::Kind::Float)
        c.float_percent_cases.push_back(file + "|" + m.name.value_or("") + "|" + key + ".percent|" +
                                        std::to_string(ours->amount->fraction()));
      else
        c.num(mw + " percent", ours->amount->fraction(), l["percent"].get<double>(), 1e-5);
    }
    if (ours->tiling) c.num(mw + " flags", *ours->tiling, l["flags"].get<double>(), 0);
    if (ours->blur) c.num(mw + " blur", *ours->blur, l["blur"].get<double>(), 1e-6);
    if (ours->u_scale) c.num(mw + " scale u", *ours->u_scale, l["scale"][0].get<double>(), 1e-6);
    if (ours->v_scale) c.num(mw + " scale v", *ours->v_scale, l["scale"][1].get<double>(), 1e-6);
    if (ours->u_offset) c.num(mw + " offset u", *ours->u_offset, l["offset"][0].get<double>(), 1e-6);
    if (ours->v_offset) c.num(mw + " offset v", *ours->v_offset, l["offset"][1].get<double>(), 1e-6);
    if (ours->rotation_deg) c.num(mw + " rotation", *ours->rotation_deg, l["rotation"].get<double>(), 1e-5);
    if (ours->col1)
      for (size_t i = 0; i < 3; ++i)
        c.num(mw + " tint_1", (*ours->col1)[i] / 255.0, l["tint_1"][i].get<double>(), 1.0 / 255.0 + 1e-6);
    if (ours->col2)
      for (size_t i = 0; i < 3; ++i)
        c.num(mw + " tint_2", (*ours->col2)[i] / 255.0, l["tint_2"][i].get<double>(), 1.0 / 255.0 + 1e-6);
  }
}

json loadJson(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

TEST(ReaderCorpus, AgreesWithLib3dsWhereLib3dsIsRight) {
  const auto files = corpusFiles();
  if (files.empty()) GTEST_SKIP() << "corpus not found at " << kCorpus << " (set P3DS_CORPUS_DIR)";
  Compare c;
  size_t compared_files = 0, compared_materials = 0;
  for (const auto& rel : files) {
    const fs::path pj = peerJson(rel, "lib3ds");
    if (!fs::exists(pj)) {
      ADD_FAILURE() << "no lib3ds reading for " << rel;
      continue;
    }
    const json lj = loadJson(pj);
    ReadResult r = read3dsFile(kCorpus / rel);
    EXPECT_EQ(r.ok, lj["ok"].get<bool>()) << rel;
    if (!r.ok || !lj["ok"].get<bool>()) continue;
    EXPECT_FALSE(r.diagnostics.hasErrors()) << rel << "\n" << allDiagnostics(r.diagnostics);
    ++compared_files;
    const std::string file = rel.generic_string();
    // Counts.
    size_t meshes = 0, faces = 0, verts = 0;
    for (const auto& o : r.file.objects)
      if (o.mesh) ++meshes, faces += o.mesh->faces.size(), verts += o.mesh->points.size();
    c.num(file + " num_meshes", static_cast<double>(meshes), lj["num_meshes"].get<double>(), 0);
    c.num(file + " num_faces", static_cast<double>(faces), lj["num_faces"].get<double>(), 0);
    c.num(file + " num_vertices", static_cast<double>(verts), lj["num_vertices"].get<double>(), 0);
    c.num(file + " num_materials", static_cast<double>(r.file.materials.size()),
          lj["num_materials"].get<double>(), 0);
    if (r.file.mesh_version)
      c.num(file + " mesh_version", *r.file.mesh_version, lj["mesh_version"].get<double>(), 0);
    if (r.file.master_scale)
      c.num(file + " master_scale", *r.file.master_scale, lj["master_scale"].get<double>(), 1e-6);
    for (const json& lm : lj["materials"]) {
      const std::string name = lm["name"].get<std::string>();
      // A lib3ds entry must agree with one of our materials of that name.
      std::vector<Compare> tries;
      for (const auto& m : r.file.materials) {
        if (m.name.value_or("") != name) continue;
        Compare t;
        compareMaterial(t, file, m, lm);
        tries.push_back(std::move(t));
      }
      if (tries.empty()) {
        c.mismatches.push_back(file + ": lib3ds material '" + name + "' not found in ours");
        continue;
      }
      ++compared_materials;
      const auto best = std::min_element(tries.begin(), tries.end(), [](const Compare& a, const Compare& b) {
        return a.mismatches.size() < b.mismatches.size();
      });
      c.checked += best->checked;
      c.mismatches.insert(c.mismatches.end(), best->mismatches.begin(), best->mismatches.end());
      c.float_percent_cases.insert(c.float_percent_cases.end(), best->float_percent_cases.begin(),
                                   best->float_percent_cases.end());
    }
  }
  std::string all;
  for (const auto& s : c.mismatches) all += s + "\n";
  EXPECT_TRUE(c.mismatches.empty()) << c.mismatches.size() << " mismatch(es):\n" << all;
  EXPECT_GT(compared_files, 30u);
  EXPECT_GT(compared_materials, 100u);
  EXPECT_GT(c.checked, 1000);

  // Every float percentage we saw is in the known-wrong list with our value, and vice versa.
  std::vector<std::string> listed;
  for (const auto& k : kKnownLib3dsWrong)
    listed.push_back(std::string(k.file) + "|" + k.material + "|" + k.field + "|" + std::to_string(k.ours));
  std::sort(listed.begin(), listed.end());
  std::sort(c.float_percent_cases.begin(), c.float_percent_cases.end());
  c.float_percent_cases.erase(std::unique(c.float_percent_cases.begin(), c.float_percent_cases.end()),
                              c.float_percent_cases.end());
  std::string seen;
  for (const auto& s : c.float_percent_cases) seen += s + "\n";
  EXPECT_EQ(c.float_percent_cases, listed) << "float percentages seen:\n" << seen;
}

// materialsOnly gives the same materials as a full read, with meshes not decoded.
TEST(ReaderCorpus, MaterialsOnlyReadsTheSameMaterials) {
  const auto files = corpusFiles();
  if (files.empty()) GTEST_SKIP() << "corpus not found at " << kCorpus << " (set P3DS_CORPUS_DIR)";
  for (const auto& rel : files) {
    ReadResult full = read3dsFile(kCorpus / rel);
    ReadResult mo = read3dsFile(kCorpus / rel, ReadOptions::materialsOnly());
    EXPECT_EQ(full.ok, mo.ok) << rel;
    EXPECT_TRUE(mo.file.objects.empty()) << rel;
    EXPECT_FALSE(mo.file.keyframer) << rel;
    ASSERT_EQ(full.file.materials.size(), mo.file.materials.size()) << rel;
    for (size_t i = 0; i < mo.file.materials.size(); ++i) {
      EXPECT_EQ(full.file.materials[i].name, mo.file.materials[i].name) << rel;
      EXPECT_EQ(full.file.materials[i].offset, mo.file.materials[i].offset) << rel;
    }
  }
}

// Every prefix of two real files (a 3ds Max export with a keyframer, and a LIN_COLOR_24 writer)
// ends cleanly.
TEST(ReaderCorpus, TruncationSweepOfRealFiles) {
  for (const char* rel : {"assimp/test/models/3DS/cube_with_diffuse_texture.3DS",
                          "online3dviewer/test/testfiles/3ds/cube_with_materials.3ds"}) {
    const fs::path p = kCorpus / rel;
    if (!fs::exists(p)) GTEST_SKIP() << "corpus file not found: " << p;
    std::ifstream in(p, std::ios::binary);
    std::vector<uint8_t> full;
    for (int ch; (ch = in.get()) != EOF;) full.push_back(static_cast<uint8_t>(ch));
    ASSERT_GT(full.size(), 1000u);
    const size_t whole_mats = read3ds(full, rel).file.materials.size();
    for (size_t n = 0; n < full.size(); ++n) {
      std::vector<uint8_t> prefix(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(n));
      ReadResult r = read3ds(prefix, rel);
      EXPECT_EQ(r.ok, n >= 6) << n;
      EXPECT_FALSE(r.diagnostics.items().empty()) << n;
      EXPECT_LE(r.file.materials.size(), whole_mats);
    }
  }
}

#ifdef P3DS_PHONG3DS_EXE
// phong3ds dump --json: exit 0 on every corpus file, 2 with one line naming the file on the
// 0-byte and the non-3DS file; well under a second (of CPU time) each.
TEST(DumpCorpus, ExitCodesAndOneLineErrors) {
  const auto files = corpusFiles();
  if (files.empty()) GTEST_SKIP() << "corpus not found at " << kCorpus << " (set P3DS_CORPUS_DIR)";
  const fs::path exe = P3DS_PHONG3DS_EXE;
  if (!fs::exists(exe)) GTEST_SKIP() << "phong3ds not built at " << exe;
  const fs::path tmp = fs::temp_directory_path() / ("p3ds_dump_test_" + std::to_string(::getpid()));
  fs::create_directories(tmp);
  for (const auto& rel : files) {
    const fs::path in = kCorpus / rel;
    std::string cmd;
    for (const std::string& part :
         {std::string("'"), exe.string(), std::string("' dump --json '"), in.string(), std::string("' > '"),
          (tmp / "out").string(), std::string("' 2> '"), (tmp / "err").string(), std::string("'")})
      cmd.append(part);
    // CPU time of the child (user + system): wall time is meaningless on a loaded machine.
    auto childCpu = [] {
      rusage ru{};
      getrusage(RUSAGE_CHILDREN, &ru);
      return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
             1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
    };
    const double c0 = childCpu();
    const int st = std::system(cmd.c_str());
    const double s = childCpu() - c0;
    ASSERT_TRUE(WIFEXITED(st)) << rel;
    const int rc = WEXITSTATUS(st);
    std::string err;
    {
      std::ifstream es(tmp / "err");
      for (std::string line; std::getline(es, line);) err.append(line).append("\n");
    }
    const bool bad = rel.filename() == "empty.3ds" || rel.filename() == "wrong.3ds";
    EXPECT_LT(s, 1.0) << rel;
    if (bad) {
      EXPECT_EQ(rc, 2) << rel;
      EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
      EXPECT_NE(err.find(rel.filename().string()), std::string::npos) << err;
    } else {
      EXPECT_EQ(rc, 0) << rel << ": " << err;
      std::ifstream os(tmp / "out");
      json j = json::parse(os, nullptr, false);
      ASSERT_FALSE(j.is_discarded()) << rel;
      EXPECT_EQ(j["materials"].size(), read3dsFile(in).file.materials.size()) << rel;
    }
  }
  fs::remove_all(tmp);
}
#endif

}  // namespace
}  // namespace p3ds::test
