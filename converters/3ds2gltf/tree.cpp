#include "converters/3ds2gltf/tree.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <set>
#include <vector>

#include "core/diag.h"
#include "core/name_match.h"
#include "core/parallel.h"
#include "core/progress.h"

namespace fs = std::filesystem;

namespace p3ds {

uint64_t fnv1a64(std::string_view bytes) {
  uint64_t h = 14695981039346656037ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

bool parseShard(std::string_view text, uint64_t& k, uint64_t& n) {
  const size_t slash = text.find('/');
  if (slash == std::string_view::npos || slash == 0 || slash + 1 == text.size()) return false;
  auto num = [](std::string_view s, uint64_t& v) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    return r.ec == std::errc() && r.ptr == s.data() + s.size();
  };
  return num(text.substr(0, slash), k) && num(text.substr(slash + 1), n) && n >= 1 && k < n;
}

namespace {

bool convertible(const std::string& name) {
  const size_t dot = name.rfind('.');
  if (dot == std::string::npos || dot == 0) return false;
  const std::string_view ext(name.data() + dot, name.size() - dot);
  return equalsNoCase(ext, ".3ds") || equalsNoCase(ext, ".mli");
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

struct Job {
  fs::path in, out;
  std::string rel;  // relative to the input folder, '/' between components
};

// The depth-first walk, one folder listing at a time (each sorted by name, files and folders
// interleaved, so files come in the order of their full relative paths). Not thread-safe: the
// caller serialises next().
class TreeWalk {
 public:
  TreeWalk(const TreeOptions& o, fs::path out_canon)
      : o_(o), out_canon_(std::move(out_canon)), ext_(o.glb ? ".glb" : ".gltf") {
    push("");
  }

  // The next file of this shard, or false at the end of the tree. Folders that cannot be listed
  // are reported through `unlisted`.
  bool next(Job& job, std::vector<std::string>& unlisted) {
    while (!stack_.empty()) {
      Frame& f = *stack_.back();
      if (!f.error.empty()) {
        unlisted.push_back(std::move(f.error));
        f.error.clear();
      }
      if (f.next == f.entries.size()) {
        stack_.pop_back();
        continue;
      }
      const Entry& e = f.entries[f.next++];
      const std::string rel = f.rel.empty() ? e.name : f.rel + "/" + e.name;
      if (e.dir) {
        push(rel);
        continue;
      }
      if (o_.shards > 1 && fnv1a64(rel) % o_.shards != o_.shard) continue;
      job.rel = rel;
      job.in = o_.in / rel;
      job.out = o_.out / (f.rel.empty() ? e.out_name : f.rel + "/" + e.out_name);
      return true;
    }
    return false;
  }

 private:
  struct Entry {
    std::string name, out_name;  // out_name: files only
    bool dir = false;
  };
  struct Frame {
    std::string rel;
    std::vector<Entry> entries;
    size_t next = 0;
    std::string error;
  };

  void push(const std::string& rel) {
    auto f = std::make_unique<Frame>();
    f->rel = rel;
    const fs::path dir = rel.empty() ? o_.in : o_.in / rel;
    std::error_code ec;
    fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
      std::error_code e2;
      std::string name = it->path().filename().string();
      if (it->is_directory(e2)) {
        if (fs::weakly_canonical(it->path(), e2) == out_canon_)
          continue;  // never descend into our own output
        f->entries.push_back({std::move(name), {}, true});
      } else if (it->is_regular_file(e2) && convertible(name)) {
        f->entries.push_back({std::move(name), {}, false});
      }
    }
    if (ec) f->error = dir.string() + ": cannot list the folder: " + ec.message();
    std::sort(f->entries.begin(), f->entries.end(),
              [](const Entry& a, const Entry& b) { return a.name < b.name; });
    // Output names from the whole listing (independent of the shard): "b.3ds" → "b.gltf"; a second
    // input of this folder with the same name up to case and extension keeps its full name.
    std::set<std::string> taken;
    for (Entry& e : f->entries) {
      if (e.dir) continue;
      const size_t dot = e.name.rfind('.');
      std::string o = e.name.substr(0, dot) + ext_;
      if (!taken.insert(lower(o)).second) {
        o = e.name + ext_;
        taken.insert(o);
      }
      e.out_name = std::move(o);
    }
    stack_.push_back(std::move(f));
  }

  const TreeOptions& o_;
  fs::path out_canon_;
  std::string ext_;
  std::vector<std::unique_ptr<Frame>> stack_;
};

// At most this many failed files are listed at the end (the rest are counted), so that memory
// stays bounded whatever the tree holds.
constexpr size_t kMaxListedFailures = 1000;

}  // namespace

int convertTree(const TreeOptions& o, const TreeFileReport& report) {
  std::error_code ec;
  if (!o.list) {
    fs::create_directories(o.out, ec);
    if (ec) {
      std::fprintf(stderr, "error: %s: cannot create output folder: %s\n", o.out.string().c_str(),
                   ec.message().c_str());
      return kExitWriteFailed;
    }
  }
  const fs::path out_canon = fs::weakly_canonical(o.out, ec);
  std::vector<std::string> unlisted;

  if (o.list) {
    TreeWalk walk(o, out_canon);
    Job j;
    size_t n = 0;
    while (walk.next(j, unlisted)) {
      std::printf("%s\n", j.in.string().c_str());
      ++n;
    }
    for (const std::string& u : unlisted) std::fprintf(stderr, "error: %s\n", u.c_str());
    if (!o.quiet) std::fprintf(stderr, "3ds2gltf: %zu file(s) to convert\n", n);
    return unlisted.empty() ? kExitOk : kExitBadInput;
  }

  // The bar needs the total: one walk that only counts, when the bar is drawn at all.
  size_t total = 0;
  if (!o.quiet && ::isatty(STDERR_FILENO)) {
    TreeWalk count(o, out_canon);
    Job j;
    std::vector<std::string> ignored;
    while (count.next(j, ignored)) ++total;
  }

  const auto t0 = std::chrono::steady_clock::now();
  Progress progress("3ds2gltf", total, o.quiet);
  TreeWalk walk(o, out_canon);
  std::mutex walk_mu, print_mu;
  size_t seen = 0, failed = 0, warnings = 0, textures_missing = 0, unlisted_failures = 0;
  ConvertOptions conv = o.conv;
  conv.texture_tree = o.in;  // step (d) of the texture lookup (core/paths.h)
  std::vector<std::string> failures;
  auto worker = [&] {
    Job j;
    for (;;) {
      {
        std::lock_guard<std::mutex> lock(walk_mu);
        if (!walk.next(j, unlisted)) return;
        ++seen;
      }
      std::error_code e2;
      fs::create_directories(j.out.parent_path(), e2);
      const ConvertResult r = convertFile(j.in, j.out, conv);
      {
        std::lock_guard<std::mutex> lock(print_mu);
        warnings += r.diagnostics.count(Severity::Warning);
        textures_missing += r.gltf_stats.missing_names.size();
        if (r.code != kExitOk) {
          ++failed;
          // The reader's errors already name the input; a write error names the output only.
          if (failures.size() < kMaxListedFailures)
            failures.push_back(r.error.rfind(j.in.string(), 0) == 0 ? r.error
                                                                    : j.in.string() + ": " + r.error);
          else
            ++unlisted_failures;
        }
        if (report) report(j.in, j.out, r);
      }
      progress.advance();
    }
  };
  // Each thread pulls the next file from the walk until it ends (a late worker finds none left).
  WorkerPool pool(resolveThreads(o.jobs));
  const int n = pool.threads();
  pool.run([&](int) { worker(); });
  progress.finish();

  std::sort(failures.begin(), failures.end());
  for (const std::string& u : unlisted) std::fprintf(stderr, "error: %s\n", u.c_str());
  for (const std::string& f : failures) std::fprintf(stderr, "failed: %s\n", f.c_str());
  if (unlisted_failures) std::fprintf(stderr, "failed: %zu more file(s) not listed\n", unlisted_failures);
  if (seen == 0) {
    // A shard of a small tree may be empty: that is not an error (the other shards hold the files).
    if (o.shards > 1 && unlisted.empty()) {
      if (!o.quiet)
        std::fprintf(stderr, "3ds2gltf: %s: no .3ds or .mli file falls in shard %llu/%llu\n",
                     o.in.string().c_str(), static_cast<unsigned long long>(o.shard),
                     static_cast<unsigned long long>(o.shards));
      return kExitOk;
    }
    std::fprintf(stderr, "error: %s: no .3ds or .mli files found\n", o.in.string().c_str());
    return kExitBadInput;
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!o.quiet || failed > 0)
    std::fprintf(
        stderr,
        "3ds2gltf: %zu of %zu files converted, %zu failed, %zu warnings, %zu textures missing, %.2f s, "
        "%.0f files/s (%d threads)\n",
        seen - failed, seen, failed, warnings, textures_missing, secs,
        secs > 0 ? static_cast<double>(seen) / secs : 0.0, n);
  return failed > 0 || !unlisted.empty() ? kExitBadInput : kExitOk;
}

}  // namespace p3ds
