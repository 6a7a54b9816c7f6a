// One run per output folder, and never over an earlier run's outputs (output_folder.h).
#include "exec/app/session/output_folder.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace toponav::app {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("toponav_out_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  return dir;
}

OutputFolder::Options Opts(bool overwrite = false) {
  return {overwrite, "toponav sim --out test", RunOutputs()};
}

TEST(OutputFolderTest, ASecondClaimIsRefusedNamingTheFirstUntilItEnds) {
  const fs::path dir = TempDir("busy");
  std::unique_ptr<OutputFolder> first, second;
  ASSERT_TRUE(OutputFolder::Claim(dir.string(), Opts(), &first).ok());
  // Another process (flock is per open file: a child's open is another run's).
  const pid_t child = fork();
  if (child == 0) {
    std::unique_ptr<OutputFolder> other;
    const exec::Status s = OutputFolder::Claim(dir.string(), Opts(), &other);
    const bool named =
        s.message().find("in use by a run that has not ended (pid " + std::to_string(getppid()) +
                         ": toponav sim --out test)") != std::string::npos;
    _exit(!s.ok() && named ? 0 : 1);
  }
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  first.reset();  // the run ended: its lock file is gone and the folder is free
  EXPECT_FALSE(fs::exists(dir / OutputFolder::kLockName));
  EXPECT_TRUE(OutputFolder::Claim(dir.string(), Opts(), &second).ok());
}

TEST(OutputFolderTest, EarlierOutputsAreRefusedOrClearedWithOverwrite) {
  const fs::path dir = TempDir("earlier");
  fs::create_directories(dir);
  std::ofstream(dir / "summary.json") << "{}";
  std::ofstream(dir / "run.bag") << "x";
  std::ofstream(dir / "notes.txt") << "mine";
  std::unique_ptr<OutputFolder> claim;
  const exec::Status refused = OutputFolder::Claim(dir.string(), Opts(), &claim);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("holds an earlier run's outputs (summary.json, run.bag)"),
            std::string::npos)
      << refused.message();
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / OutputFolder::kLockName));  // left as it was found
  ASSERT_TRUE(OutputFolder::Claim(dir.string(), Opts(/*overwrite=*/true), &claim).ok());
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / "run.bag"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));  // not an output: kept
}

TEST(OutputFolderTest, AnEmptyNameIsRefusedAsSuch) {
  std::unique_ptr<OutputFolder> claim;
  const exec::Status s = OutputFolder::Claim("", Opts(), &claim);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "the output folder's name (--out, or emulate's --dir) is empty");
}

TEST(OutputFolderTest, AFolderThatCannotBeCreatedIsNamed) {
  const fs::path file = TempDir("file");
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "a file";
  std::unique_ptr<OutputFolder> claim;
  const exec::Status s = OutputFolder::Claim((file / "sub").string(), Opts(), &claim);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("cannot create the output folder"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace toponav::app
