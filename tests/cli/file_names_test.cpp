// Output file names from material names (cli/file_names.h).
#include "cli/file_names.h"

#include <gtest/gtest.h>

namespace p3ds::cli {
namespace {

TEST(FileNames, UnsafeBytesBecomeUnderscores) {
  EXPECT_EQ(safeFileName("Red Metal"), "Red_Metal");
  EXPECT_EQ(safeFileName("../etc/passwd"), "___etc_passwd");
  EXPECT_EQ(safeFileName("a-b_C9"), "a-b_C9");
  EXPECT_EQ(safeFileName(std::string("\xC3\xA9t\xC3\xA9\n")), "__t___");  // UTF-8 bytes, a newline
  EXPECT_EQ(safeFileName(""), "unnamed");
}

TEST(FileNames, DistinctInOrder) {
  EXPECT_EQ(distinctFileNames({"a", "b"}), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(distinctFileNames({"a b", "a/b", "a_b"}), (std::vector<std::string>{"a_b", "a_b_2", "a_b_3"}));
  // A suffixed name that another material already holds is passed over.
  EXPECT_EQ(distinctFileNames({"a", "a_2", "a"}), (std::vector<std::string>{"a", "a_2", "a_3"}));
  EXPECT_EQ(distinctFileNames({"", ""}), (std::vector<std::string>{"unnamed", "unnamed_2"}));
}

}  // namespace
}  // namespace p3ds::cli
