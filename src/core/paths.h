#pragma once
// Safe lookup of the texture files a .3ds names.
//
// Old files store DOS 8.3 names, often upper case ("TEST.PNG", "UVTRANSF.PNG") while the file on
// disk differs in case or was never truncated ("test.png", "UVTransformTestImg.png"); see
// docs/FORMAT_3DS.md §5. resolveTexture tries, in this order, and across all
// allowed folders in the order given (the model's folder first, then each --texture-path):
//   1. the name as written,
//   2. the same name compared case-insensitively (ASCII), component by component,
//   3. the 8.3 form: a file whose name, truncated to 8 characters of base and 3 of extension,
//      equals the name case-insensitively; a "PREFIX~N" base matches any base starting with
//      PREFIX (Windows short names). Several candidates: the first in byte order wins.
// The first stage that finds a regular file wins.
//
// Refused (with a reason, never looked up): an empty name, a NUL byte, an absolute path
// ("/x", "\\x"), a drive letter ("C:..."), a ".." component. Relative sub-folders are allowed
// with '/' or '\' as separator ("maps\\wood.jpg"). A match whose canonical path (symlinks
// resolved) is not inside the canonical allowed folder is refused too.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace p3ds {

struct TextureLookup {
  std::optional<std::filesystem::path> path;  // the file found, when found
  bool refused = false;                       // the name was unsafe (not looked up)
  std::string message;  // why nothing was found / how it was found ("matched by 8.3 name")
};

TextureLookup resolveTexture(std::string_view name, const std::vector<std::filesystem::path>& folders);

// "UVTransformTestImg.png" → "UVTRANSF.PNG" (upper-cased 8.3 form of a file name).
std::string dosName83(std::string_view filename);

// ASCII case-insensitive equality.
bool equalsNoCase(std::string_view a, std::string_view b);

}  // namespace p3ds
