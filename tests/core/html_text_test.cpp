// htmlEscape: the five characters HTML gives meaning to become references; nothing else changes.
#include "core/html_text.h"

#include <gtest/gtest.h>

namespace p3ds {
namespace {

TEST(HtmlText, EscapesTheFiveCharactersOfMarkup) {
  EXPECT_EQ(htmlEscape("a & b"), "a &amp; b");
  EXPECT_EQ(htmlEscape("<b>"), "&lt;b&gt;");
  EXPECT_EQ(htmlEscape("say \"hi\""), "say &quot;hi&quot;");
  EXPECT_EQ(htmlEscape("it's"), "it&#39;s");
  EXPECT_EQ(htmlEscape("&amp;"), "&amp;amp;");  // already escaped text is escaped again
}

TEST(HtmlText, KeepsEveryOtherByte) {
  EXPECT_EQ(htmlEscape(""), "");
  EXPECT_EQ(htmlEscape("n = 10^2 · Phong/Blinn"), "n = 10^2 · Phong/Blinn");
  const std::string with_nul("a\0b", 3);
  EXPECT_EQ(htmlEscape(with_nul), with_nul);
}

}  // namespace
}  // namespace p3ds
