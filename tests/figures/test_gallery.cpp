// index.html: relative links only, every image with its expected size, the check script.
#include <gtest/gtest.h>

#include "figures/gallery.h"

namespace p3ds::figures {
namespace {

TEST(Gallery, ImagesCarryExpectedSizesAndRelativePaths) {
  GallerySection s{
      "fig5", "Figure 5", "caption <&>", {{"fig5.png", "strip", 1620, 330}}, "", {{"fig5/a b.png", "a"}}};
  const std::string html = galleryHtml({s}, "intro");
  EXPECT_NE(html.find("<img src=\"fig5.png\""), std::string::npos);
  EXPECT_NE(html.find("data-expect-width=\"1620\" data-expect-height=\"330\""), std::string::npos);
  EXPECT_NE(html.find("caption &lt;&amp;&gt;"), std::string::npos);
  EXPECT_NE(html.find("href=\"fig5/a%20b.png\""), std::string::npos);
  EXPECT_NE(html.find("id=\"image-check\""), std::string::npos);
  EXPECT_NE(html.find("<section id=\"fig5\">"), std::string::npos);
  EXPECT_EQ(html.find("file:"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);  // nothing fetched from anywhere
}

TEST(Gallery, ThumbnailsShowSmallButExpectTheNaturalSize) {
  GallerySection s{"fig2", "Figure 2", "c", {{"fig2.png", "plot", 760, 480, 190}}, "", {}};
  const std::string html = galleryHtml({s}, "intro");
  EXPECT_NE(html.find("width=\"190\" height=\"120\" data-expect-width=\"760\" data-expect-height=\"480\""),
            std::string::npos);
}

}  // namespace
}  // namespace p3ds::figures
