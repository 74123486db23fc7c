#pragma once
// The name rules of the texture lookup (paths.h rules 2–4): texture names as old .3ds files
// store them (DOS 8.3, upper case, cut to 12 characters) against the names on disk. Pure
// functions of the two names; ASCII case only (other bytes compare as they are).
#include <string>
#include <string_view>
#include <vector>

namespace p3ds {

// ASCII case-insensitive equality.
bool equalsNoCase(std::string_view a, std::string_view b);

// "UVTransformTestImg.png" → "UVTRANSF.PNG" (upper-cased 8.3 form of a file name: spaces and
// dots before the last dot dropped, base cut to 8 characters and extension to 3).
std::string dosName83(std::string_view filename);

// The components of a stored name: split on '/' and '\', empty and "." components dropped.
std::vector<std::string> splitComponents(std::string_view name);

// Rule 3: `on_disk`'s 8.3 form equals `wanted` case-insensitively, or `wanted` is a Windows
// short name "PREFIX~N.EXT" whose PREFIX starts on_disk's base and whose EXT is its 8.3 extension.
bool match83(std::string_view wanted, std::string_view on_disk);

// Rule 4: `stored` was cut from the longer `on_disk` — it is 12 characters long or has an
// extension shorter than on_disk's ("crate-base.p", "STONE.TI"), and starts on_disk
// case-insensitively. (That exactly one image of a folder matches is the lookup's to check.)
bool matchCut(std::string_view stored, std::string_view on_disk);

}  // namespace p3ds
