#pragma once
// phong3ds subcommands. Each cmd_*.cpp registers one command with a static Registrar; main.cpp
// dispatches on argv[1]. Shared CLI contract (SPEC §8): --help to stdout, exit 0; usage errors to
// stderr, exit 1; 2 unreadable/invalid input; 3 unsupported feature; 4 output not written;
// -v one-line statistics; -q quiet; progress only on a terminal.
#include <functional>
#include <string>
#include <vector>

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

}  // namespace p3ds::cli
