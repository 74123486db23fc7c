#pragma once
// The command-line layer both programs share (phong3ds and 3ds2gltf; library p3ds::cli, which
// links nothing but core): option values, range-checked numbers, usage errors and diagnostics,
// with the contract of docs/CLI.md — usage errors on stderr with exit code 1, diagnostics one
// line each on stderr. Each program keeps its own help text and option table; these are the
// steps every option loop shares.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/diag.h"

namespace p3ds::cli {

// The value after option args[i]: moves i onto it and returns true, or returns false when
// args[i] is the last argument.
bool nextArg(const std::vector<std::string>& args, size_t& i, std::string& value);

// A decimal integer in [lo, hi], the whole string (no sign other than '-', no spaces, no
// trailing characters); false otherwise, out untouched.
bool parseInt(const std::string& s, long long lo, long long hi, int& out);

// Prints "<program>: <message> (see '<program> --help')" to stderr and returns kExitUsage.
// `program` is what the user typed before the options: "3ds2gltf", "phong3ds render".
int usageError(const std::string& program, const std::string& message);

// How printDiagnostics prints.
struct DiagnosticsStyle {
  std::string prefix;           // before every line ("phong3ds render: "), may be empty
  bool quiet = false;           // errors only
  bool info = false;            // info lines too, tagged "info: "
  size_t max_shown = SIZE_MAX;  // then one line counting the rest ("-v shows all")
};

// Prints diag's lines to stderr, one each: errors tagged "error: ", warnings as
// Diagnostic::str() words them ("warning: …"). Returns true if one printed error reads exactly
// `error` (the caller then need not print it a second time).
bool printDiagnostics(const Diagnostics& diag, const DiagnosticsStyle& style, const std::string& error = {});

}  // namespace p3ds::cli
