// core/name_match.h: the name rules of the texture lookup on their own, by the definitions in
// paths.h (rule 3: the 8.3 form and Windows short names; rule 4: cut names).
#include "core/name_match.h"

#include <gtest/gtest.h>

namespace p3ds {
namespace {

TEST(NameMatch, SplitsOnBothSeparatorsAndDropsEmptyAndDot) {
  EXPECT_EQ(splitComponents("maps\\wood.jpg"), (std::vector<std::string>{"maps", "wood.jpg"}));
  EXPECT_EQ(splitComponents("./a//b/"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(splitComponents("../x"), (std::vector<std::string>{"..", "x"}));  // refused by the lookup
  EXPECT_TRUE(splitComponents("/./").empty());
}

TEST(NameMatch, EightDotThreeFormAndShortNames) {
  EXPECT_TRUE(match83("UVTRANSF.PNG", "UVTransformTestImg.png"));
  EXPECT_TRUE(match83("uvtransf.png", "UVTransformTestImg.png"));
  EXPECT_FALSE(match83("UVTRANSX.PNG", "UVTransformTestImg.png"));
  EXPECT_TRUE(match83("BERETT~1.JPE", "beretta_grip.jpeg"));   // prefix before ~, 8.3 extension
  EXPECT_FALSE(match83("BERETT~1.JPG", "beretta_grip.jpeg"));  // extension differs from JPE
  EXPECT_FALSE(match83("BERETT~X.JPG", "beretta_grip.jpeg"));  // ~ not followed by digits only
  EXPECT_FALSE(match83("~1.JPG", "beretta_grip.jpeg"));        // no prefix
}

TEST(NameMatch, CutNames) {
  EXPECT_TRUE(matchCut("crate-base.t", "crate-base.tga"));   // 12 characters
  EXPECT_TRUE(matchCut("STONE.TI", "stone.tiff"));           // extension shorter than the file's
  EXPECT_FALSE(matchCut("STONE.TIF", "stone.tiff.bak"));     // 9 characters, extension not shorter
  EXPECT_FALSE(matchCut("crate-base.t", "crate-base.t"));    // not longer: not a cut
  EXPECT_FALSE(matchCut("crate-bases.", "crate-base.tga"));  // not its start
}

}  // namespace
}  // namespace p3ds
