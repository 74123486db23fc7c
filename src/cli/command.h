#pragma once
// phong3ds subcommands. Each cmd_*.cpp registers one command with a static Registrar; main.cpp
// dispatches on argv[1]. The CLI contract (docs/CLI.md): --help to stdout, exit 0; usage errors
// to stderr, exit 1; 2 unreadable/invalid input; 3 unsupported feature; 4 output not written;
// -v one-line statistics; -q quiet; progress only on a terminal. The option loops' steps are
// the layer both programs share (cli/args.h).
#include <functional>
#include <string>
#include <vector>

#include "cli/args.h"
#include "core/diag.h"

namespace p3ds::cli {

struct Command {
  std::string name;
  std::string summary;  // one line for `phong3ds --help`
  // args excludes the program and command names.
  std::function<int(const std::vector<std::string>& args)> run;
};

std::vector<Command>& registry();

struct Registrar {
  explicit Registrar(Command c) { registry().push_back(std::move(c)); }
};

// Prints diag's warnings and errors to stderr, one line each, "phong3ds <cmd>: [error: ]…";
// with quiet only the errors. Info lines are not printed.
void printDiagnostics(const std::string& cmd, const Diagnostics& diag, bool quiet);

}  // namespace p3ds::cli
