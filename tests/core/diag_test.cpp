// core/diag.h: one diagnostic is one line "file @0xOFF in where: [warning: ]message", with the
// empty parts left out and control characters shown as \xNN.
#include "core/diag.h"

#include <gtest/gtest.h>

namespace p3ds {
namespace {

TEST(HexOffset, UpperCaseWithPrefix) {
  EXPECT_EQ(hexOffset(0), "0x0");
  EXPECT_EQ(hexOffset(0x1A2C), "0x1A2C");
  EXPECT_EQ(hexOffset(0xFFFFFFFFFFFFFFFFull), "0xFFFFFFFFFFFFFFFF");
}

TEST(EscapeControl, ControlBytesAndDeleteOnly) {
  EXPECT_EQ(escapeControl("plain"), "plain");
  EXPECT_EQ(escapeControl(std::string_view("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(escapeControl("line\nnext\r\t"), "line\\x0Anext\\x0D\\x09");
  EXPECT_EQ(escapeControl("\x1F\x7F"), "\\x1F\\x7F");
  EXPECT_EQ(escapeControl(" ~"), " ~");                    // 0x20 and 0x7E are printable
  EXPECT_EQ(escapeControl("caf\xC3\xA9"), "caf\xC3\xA9");  // UTF-8 kept as it is
}

TEST(Diagnostic, EveryPartPresent) {
  const Diagnostic d{Severity::Error, "model.3ds", 0x1A2C, "M3DMAGIC/MDATA",
                     "chunk length 4096 exceeds parent end 0x1A40"};
  EXPECT_EQ(d.str(), "model.3ds @0x1A2C in M3DMAGIC/MDATA: chunk length 4096 exceeds parent end 0x1A40");
}

TEST(Diagnostic, EmptyPartsAreLeftOut) {
  EXPECT_EQ((Diagnostic{Severity::Error, "", std::nullopt, "", "bad"}).str(), "bad");
  EXPECT_EQ((Diagnostic{Severity::Warning, "", std::nullopt, "", "lossy"}).str(), "warning: lossy");
  EXPECT_EQ((Diagnostic{Severity::Error, "", 16, "", "x"}).str(), "@0x10: x");
  EXPECT_EQ((Diagnostic{Severity::Error, "", std::nullopt, "materials[0]", "x"}).str(), "in materials[0]: x");
  EXPECT_EQ((Diagnostic{Severity::Info, "f.json", std::nullopt, "", "x"}).str(), "f.json: x");
  EXPECT_EQ((Diagnostic{Severity::Warning, "f", 1, "w", "x"}).str(), "f @0x1 in w: warning: x");
}

TEST(Diagnostic, NeverSpansTwoLines) {
  const Diagnostic d{Severity::Error, "a\nb.3ds", std::nullopt, "MAT\rNAME", "name 'x\ny'"};
  EXPECT_EQ(d.str(), "a\\x0Ab.3ds in MAT\\x0DNAME: name 'x\\x0Ay'");
}

TEST(Diagnostics, FileNameFilledInAndCounts) {
  Diagnostics ds("first.3ds");
  ds.warn("a", "w1");
  ds.errorAt(8, "b", "e1");
  ds.info("c", "i1");
  EXPECT_TRUE(ds.hasErrors());
  EXPECT_EQ(ds.count(Severity::Warning), 1u);
  EXPECT_EQ(ds.count(Severity::Error), 1u);
  EXPECT_EQ(ds.count(Severity::Info), 1u);
  ds.setFile("renamed.3ds");
  for (const Diagnostic& d : ds.items()) EXPECT_EQ(d.file, "renamed.3ds");
  EXPECT_EQ(ds.items()[1].str(), "renamed.3ds @0x8 in b: e1");

  Diagnostics other("other.3ds");
  other.warn("", "w2");
  ds.append(other);
  ASSERT_EQ(ds.items().size(), 4u);
  EXPECT_EQ(ds.items()[3].file, "other.3ds");  // appended entries keep their own file
  EXPECT_FALSE(other.hasErrors());
}

}  // namespace
}  // namespace p3ds
