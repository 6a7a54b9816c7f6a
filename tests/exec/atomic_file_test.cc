// Output files are replaced whole or not at all (exec/atomic_file.h).
#include "exec/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/support/file_size_limit.h"
#include "tests/support/temp_dir.h"

namespace toponav::exec {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) { return toponav::testing::TempDir("atomic_file", name); }

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(AtomicFileTest, WritesAndReplacesWholeFiles) {
  const fs::path dir = TempDir("replace");
  const std::string path = (dir / "a.json").string();
  ASSERT_TRUE(WriteFileAtomically(path, std::string("first"), "summary").ok());
  EXPECT_EQ(Read(path), "first");
  ASSERT_TRUE(WriteFileAtomically(path, std::string("second, longer"), "summary").ok());
  EXPECT_EQ(Read(path), "second, longer");
  EXPECT_FALSE(fs::exists(TemporaryNameFor(path)));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

// A write that fails part way (the disk full after 4 kB) leaves the previous file as it was and
// no temporary file, and the message names the path, the file's role and the reason.
TEST(AtomicFileTest, AFailedWriteKeepsThePreviousFile) {
  const fs::path dir = TempDir("full");
  const std::string path = (dir / "map.tpm").string();
  ASSERT_TRUE(WriteFileAtomically(path, std::string("the last good map"), "map").ok());
  const std::vector<uint8_t> big(64 * 1024, 7);
  Status s = Status::Ok();
  {
    const testing::FileSizeLimit limit(4096);
    s = WriteFileAtomically(path, big, "map");
  }
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(path + ": cannot write the map (write): "), std::string::npos)
      << s.message();
  EXPECT_EQ(Read(path), "the last good map");
  EXPECT_FALSE(fs::exists(TemporaryNameFor(path)));
}

TEST(AtomicFileTest, AMissingFolderIsNamed) {
  const Status s = WriteFileAtomically("/nonexistent_toponav/x.json", std::string("x"), "summary");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent_toponav/x.json: cannot write the summary (create)"),
            std::string::npos)
      << s.message();
}

}  // namespace
}  // namespace toponav::exec
