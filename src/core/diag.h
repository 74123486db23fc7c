#pragma once
// Diagnostics: what went wrong in the input, and where.
//
// A data error names the file, the byte offset and the chunk path, e.g.
//   model.3ds @0x1A2C in M3DMAGIC/MDATA/MAT_ENTRY/MAT_DIFFUSE: chunk length 4096 exceeds parent end 0x1A40
// Programmer errors assert; lossy mappings are warnings; a fatal input problem is an error.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace p3ds {

enum class Severity { Info, Warning, Error };

struct Diagnostic {
  Severity severity = Severity::Warning;
  std::string file;                // input file name as the user gave it (may be empty)
  std::optional<uint64_t> offset;  // byte offset in the file, when the problem has one
  std::string where;               // chunk path ("M3DMAGIC/MDATA/MAT_ENTRY") or JSON key path
  std::string message;

  // One line: "file @0xOFF in where: message" (parts that are empty are left out). Names from
  // the input can hold any byte: control characters in every part are shown as \xNN
  // (escapeControl), so a diagnostic never spans two lines.
  std::string str() const;
};

// An ordered list of diagnostics, with the file name filled in for every entry.
class Diagnostics {
 public:
  explicit Diagnostics(std::string file = {}) : file_(std::move(file)) {}

  void add(Severity s, std::optional<uint64_t> offset, std::string where, std::string message);
  void info(std::string where, std::string message) {
    add(Severity::Info, std::nullopt, std::move(where), std::move(message));
  }
  void warn(std::string where, std::string message) {
    add(Severity::Warning, std::nullopt, std::move(where), std::move(message));
  }
  void error(std::string where, std::string message) {
    add(Severity::Error, std::nullopt, std::move(where), std::move(message));
  }
  void warnAt(uint64_t offset, std::string where, std::string message) {
    add(Severity::Warning, offset, std::move(where), std::move(message));
  }
  void errorAt(uint64_t offset, std::string where, std::string message) {
    add(Severity::Error, offset, std::move(where), std::move(message));
  }

  const std::vector<Diagnostic>& items() const { return items_; }
  const std::string& file() const { return file_; }
  void setFile(std::string file);
  bool hasErrors() const;
  size_t count(Severity s) const;
  void append(const Diagnostics& other);

 private:
  std::string file_;
  std::vector<Diagnostic> items_;
};

// Process exit codes shared by every program (docs/CLI.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitUsage = 1,        // bad command line
  kExitBadInput = 2,     // unreadable or invalid input
  kExitUnsupported = 3,  // valid input using a feature we do not support
  kExitWriteFailed = 4,  // output could not be written
};

// "0x1A2C"
std::string hexOffset(uint64_t v);

// The text with each control character (bytes 0x00-0x1F and 0x7F) replaced by "\xNN"
// (upper-case hex); every other byte, UTF-8 included, is kept as it is.
std::string escapeControl(std::string_view text);

}  // namespace p3ds
