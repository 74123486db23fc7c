// core/atomic_file.h: an output appears whole or not at all, and never replaces an input.
#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "temp_dir.h"

namespace p3ds {
namespace {

namespace fs = std::filesystem;
using test::readText;
using test::TempDir;
using test::writeText;

size_t entries(const fs::path& dir) {
  return static_cast<size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(AtomicFile, NothingAppearsBeforeCommitAndTheWholeFileAfter) {
  TempDir t("commit");
  const fs::path out = t.root / "out.txt";
  writeText(out, "old");
  {
    AtomicFile f(out);
    ASSERT_TRUE(f.ok()) << f.error();
    EXPECT_EQ(f.tempPath().parent_path(), t.root);  // same folder: the rename cannot cross devices
    EXPECT_EQ(f.tempPath().filename().string().rfind(".out.txt.tmp-", 0), 0u) << f.tempPath();
    ASSERT_TRUE(f.write("new "));
    ASSERT_TRUE(f.write("text"));
    EXPECT_EQ(readText(out), "old");  // readers still see the old file
    EXPECT_TRUE(fs::exists(f.tempPath()));
    ASSERT_TRUE(f.commit()) << f.error();
  }
  EXPECT_EQ(readText(out), "new text");
  EXPECT_EQ(entries(t.root), 1u);  // no temporary left
  struct stat st {};
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST(AtomicFile, WithoutCommitTheOldFileStaysAndTheTemporaryGoes) {
  TempDir t("abandon");
  const fs::path out = t.root / "out.bin";
  writeText(out, "old");
  fs::path temp;
  {
    AtomicFile f(out);
    ASSERT_TRUE(f.ok()) << f.error();
    temp = f.tempPath();
    ASSERT_TRUE(f.write("half"));
  }
  EXPECT_FALSE(fs::exists(temp));
  EXPECT_EQ(readText(out), "old");
  EXPECT_EQ(entries(t.root), 1u);
}

TEST(AtomicFile, RefusesADestinationThatIsAnInput) {
  TempDir t("input");
  const fs::path in = t.root / "model.3ds";
  writeText(in, "input");
  fs::create_hard_link(in, t.root / "other_name.3ds");
  const std::string err = writeFileAtomic(t.root / "other_name.3ds", std::string("x"), {in});
  EXPECT_NE(err.find("refusing to overwrite the input"), std::string::npos) << err;
  EXPECT_EQ(readText(in), "input");
  EXPECT_EQ(entries(t.root), 2u);
  // Control: another destination is written.
  EXPECT_EQ(writeFileAtomic(t.root / "out.3ds", std::string("x"), {in}), "");
  EXPECT_EQ(readText(t.root / "out.3ds"), "x");
}

TEST(AtomicFile, UnwritableFolderIsOneLineError) {
  TempDir t("nofolder");
  const std::string err = writeFileAtomic(t.root / "missing" / "out.txt", std::string("x"));
  EXPECT_NE(err.find("cannot create a file in"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(t.root / "missing"));
}

TEST(SameFile, SameInodeNotSameName) {
  TempDir t("same");
  writeText(t.root / "a", "1");
  writeText(t.root / "b", "1");
  fs::create_symlink(t.root / "a", t.root / "link");
  EXPECT_TRUE(sameFile(t.root / "a", t.root / "a"));
  EXPECT_TRUE(sameFile(t.root / "a", t.root / "link"));
  EXPECT_TRUE(sameFile(t.root / "a", t.root / "." / "a"));
  EXPECT_FALSE(sameFile(t.root / "a", t.root / "b"));  // same bytes, different files
  EXPECT_FALSE(sameFile(t.root / "a", t.root / "missing"));
}

}  // namespace
}  // namespace p3ds
