#pragma once
// The project's one float → decimal step for text formats. A float widened to double prints
// with its binary noise (0.3f is 0.30000001192092896); JSON writers print doubles shortest, so
// they are handed the double nearest to the float's own shortest decimal instead (0.3f → 0.3):
// the text then reads back as exactly the same float.
#include <optional>

namespace p3ds {

// The double nearest to the shortest decimal that reads back as `f`; nullopt when f is NaN or
// infinite (JSON has no such numbers: each format states what it writes instead).
std::optional<double> shortestDouble(float f);

}  // namespace p3ds
