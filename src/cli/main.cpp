// phong3ds: dump, swatch, render, figures and bench (docs/CLI.md).
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/command.h"
#include "core/diag.h"
#include "core/heap.h"
#include "p3ds/version.h"

namespace p3ds::cli {

std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}

void printDiagnostics(const std::string& cmd, const Diagnostics& diag, bool quiet) {
  DiagnosticsStyle style;
  style.prefix = "phong3ds " + cmd + ": ";
  style.quiet = quiet;
  printDiagnostics(diag, style);
}

}  // namespace p3ds::cli

namespace {

void printHelp() {
  std::printf(
      "phong3ds %s — 3D Studio / 3ds Max Phong materials: inspect, preview, reproduce the paper's "
      "figures\n\n",
      P3DS_VERSION);
  std::printf("usage: phong3ds COMMAND [options]   (phong3ds COMMAND --help for each)\n\ncommands:\n");
  auto commands = p3ds::cli::registry();
  std::sort(commands.begin(), commands.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (const auto& c : commands) std::printf("  %-8s  %s\n", c.name.c_str(), c.summary.c_str());
  std::printf(
      "\nexit codes: 0 ok, 1 usage, 2 unreadable or invalid input, 3 unsupported feature, 4 output not "
      "written\n");
}

}  // namespace

int main(int argc, char** argv) {
  p3ds::keepHeapMapped();  // big image buffers reuse pages already faulted in (core/heap.h)
  if (argc < 2) {
    printHelp();
    return p3ds::kExitUsage;
  }
  std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h" || cmd == "help") {
    printHelp();
    return p3ds::kExitOk;
  }
  if (cmd == "--version") {
    std::printf("phong3ds %s\n", P3DS_VERSION);
    return p3ds::kExitOk;
  }
  for (const auto& c : p3ds::cli::registry()) {
    if (c.name == cmd) return c.run(std::vector<std::string>(argv + 2, argv + argc));
  }
  std::fprintf(stderr, "phong3ds: unknown command '%s' (see 'phong3ds --help')\n", cmd.c_str());
  return p3ds::kExitUsage;
}
