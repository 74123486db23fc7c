#pragma once
// phong3ds subcommands. Each cmd_*.cpp registers one command with a static Registrar; main.cpp
// dispatches on argv[1]. Shared CLI contract (SPEC §8): --help to stdout, exit 0; usage errors to
// stderr, exit 1; 2 unreadable/invalid input; 3 unsupported feature; 4 output not written;
// -v one-line statistics; -q quiet; progress only on a terminal.
#include <functional>
#include <string>
#include <vector>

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

// Prints "phong3ds <cmd>: <message>" to stderr and returns kExitUsage.
int usageError(const std::string& cmd, const std::string& message);

// The argument loops' shared steps. nextArg: the value after option args[i] — moves i onto it
// and returns true, or returns false when args[i] is the last argument.
bool nextArg(const std::vector<std::string>& args, size_t& i, std::string& value);
// A decimal integer in [lo, hi], the whole string (no sign other than '-', no spaces, no
// trailing characters); false otherwise, out untouched.
bool parseInt(const std::string& s, long long lo, long long hi, int& out);
// Prints diag's warnings and errors to stderr, one line each, "phong3ds <cmd>: [error: ]…";
// with quiet only the errors. Info lines are not printed.
void printDiagnostics(const std::string& cmd, const Diagnostics& diag, bool quiet);

}  // namespace p3ds::cli
