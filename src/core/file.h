#pragma once
// Whole-file input: one open, one fstat, one read (no iostreams: the first std::ifstream of a
// process sets up locale facets, a cost of the order of a small conversion).
//
// Regular files are read to exactly their fstat size; anything else (a pipe, a character
// device) is read until end of file. Every reader of a whole input file in the project goes
// through here, and each phrases the failure for its own audience from FileStatus.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace p3ds {

struct FileStatus {
  enum class Kind {
    Ok,
    NoSuchFile,   // open() failed with ENOENT
    IsDirectory,  // the path names a folder
    CannotOpen,   // open() failed otherwise (errno in sys_errno)
    TooLarge,     // more than max_bytes (size holds the file's size, or the bytes seen so far)
    ReadFailed,   // fstat() or read() failed, or a regular file ended before its size
  };
  Kind kind = Kind::Ok;
  int sys_errno = 0;  // errno of the failing call (0 when none)
  uint64_t size = 0;  // bytes read on success; the size that was refused for TooLarge

  bool ok() const { return kind == Kind::Ok; }
};

// Reads the whole file at path into out (replacing its contents). On failure out is empty.
FileStatus readWholeFile(const std::filesystem::path& path, std::vector<uint8_t>& out,
                         uint64_t max_bytes = UINT64_MAX);

// readWholeFile with a one-line reason: "is a directory", "cannot open: <strerror>",
// "file of N bytes is larger than the limit of M", "cannot read". Refuses files larger than
// max_bytes (4 GiB by default).
bool readFile(const std::filesystem::path& path, std::vector<uint8_t>& out, std::string& error,
              uint64_t max_bytes = uint64_t{4} << 30);

}  // namespace p3ds
