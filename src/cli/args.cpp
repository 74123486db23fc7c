// The shared command-line steps (args.h).
#include "cli/args.h"

#include <charconv>
#include <cstdio>

namespace p3ds::cli {

bool nextArg(const std::vector<std::string>& args, size_t& i, std::string& value) {
  if (i + 1 >= args.size()) return false;
  value = args[++i];
  return true;
}

bool parseInt(const std::string& s, long long lo, long long hi, int& out) {
  long long v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || v < lo || v > hi) return false;
  out = static_cast<int>(v);
  return true;
}

int usageError(const std::string& program, const std::string& message) {
  std::fprintf(stderr, "%s: %s (see '%s --help')\n", program.c_str(), message.c_str(), program.c_str());
  return kExitUsage;
}

bool printDiagnostics(const Diagnostics& diag, const DiagnosticsStyle& style, const std::string& error) {
  size_t shown = 0, hidden = 0;
  bool printed_error = false;
  for (const Diagnostic& x : diag.items()) {
    const bool print = x.severity == Severity::Error || (!style.quiet && x.severity == Severity::Warning) ||
                       (style.info && x.severity == Severity::Info);
    if (!print) continue;
    if (shown == style.max_shown) {
      ++hidden;
      continue;
    }
    // Diagnostic::str() already says "warning:" for warnings.
    const char* tag = x.severity == Severity::Error  ? "error: "
                      : x.severity == Severity::Info ? "info: "
                                                     : "";
    const std::string line = x.str();
    std::fprintf(stderr, "%s%s%s\n", style.prefix.c_str(), tag, line.c_str());
    printed_error |= x.severity == Severity::Error && !error.empty() && line == error;
    ++shown;
  }
  if (hidden > 0)
    std::fprintf(stderr, "%s%s: %zu more diagnostic(s) not shown (-v shows all)\n", style.prefix.c_str(),
                 diag.file().c_str(), hidden);
  return printed_error;
}

}  // namespace p3ds::cli
