// The shared atomic write (common/atomicWrite): the content reaches the target only
// through fsync + rename, a failure at any step leaves the previous file and no
// temporary behind, and the temporary is hidden while it exists.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/atomicWrite.hpp"

namespace fs = std::filesystem;
using namespace wetgran::common;

namespace {

fs::path freshFolder(const std::string& name) {
  const fs::path folder =
      fs::temp_directory_path() / ("wetgran-common-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Names of everything in `folder`, hidden files included.
std::vector<std::string> entries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename().string());
  return names;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(AtomicWrite, TemporaryIsHiddenBesideTheTarget) {
  const std::string temporary = temporaryPathFor("/some/folder/flowRule");
  EXPECT_EQ(fs::path(temporary).parent_path(), fs::path("/some/folder"));
  EXPECT_EQ(fs::path(temporary).filename().string().rfind(".flowRule.partial-", 0), 0u) << temporary;
}

TEST(AtomicWrite, WritesAndReplacesLeavingOnlyTheTarget) {
  const fs::path folder = freshFolder("replace");
  const std::string path = (folder / "flowRule").string();
  writeTextAtomically(path, "first");
  writeTextAtomically(path, "second");
  EXPECT_EQ(slurp(path), "second");
  EXPECT_EQ(entries(folder), std::vector<std::string>{"flowRule"});
  fs::remove_all(folder);
}

TEST(AtomicWrite, TheFsyncStepIsOnThePath) {
  // commitTemporary flushes the temporary before the rename: one that was never
  // written cannot be opened for fsync, and the error says so, naming the target.
  const fs::path folder = freshFolder("fsync");
  const std::string path = (folder / "checkpoint.h5").string();
  const std::string e = errorOf([&] { writeAtomically(path, [](const std::string&) {}); });
  EXPECT_NE(e.find("checkpoint.h5"), std::string::npos) << e;
  EXPECT_NE(e.find("to flush it"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(entries(folder).empty());
  // A written temporary goes through fsync(file), rename, fsync(folder).
  writeAtomically(path, [](const std::string& temporary) { std::ofstream(temporary) << "data"; });
  EXPECT_EQ(slurp(path), "data");
  EXPECT_EQ(entries(folder), std::vector<std::string>{"checkpoint.h5"});
  fs::remove_all(folder);
}

TEST(AtomicWrite, AFailingWriterLeavesTheOldFileAndNoTemporary) {
  const fs::path folder = freshFolder("fail");
  const std::string path = (folder / "fields.h5").string();
  writeTextAtomically(path, "old");
  EXPECT_THROW(writeAtomically(path,
                               [](const std::string& temporary) {
                                 std::ofstream(temporary) << "half of the new";
                                 throw std::runtime_error("disk full");
                               }),
               std::runtime_error);
  EXPECT_EQ(slurp(path), "old");
  EXPECT_EQ(entries(folder), std::vector<std::string>{"fields.h5"});
  fs::remove_all(folder);
}

TEST(AtomicWrite, AFailedRenameLeavesNoTemporary) {
  // The target is a non-empty folder: rename(2) refuses, the temporary is removed.
  const fs::path folder = freshFolder("rename");
  fs::create_directories(folder / "muTable" / "inside");
  const std::string e = errorOf([&] { writeTextAtomically((folder / "muTable").string(), "x"); });
  EXPECT_NE(e.find("muTable"), std::string::npos) << e;
  EXPECT_EQ(entries(folder), std::vector<std::string>{"muTable"});
  fs::remove_all(folder);
}

TEST(AtomicWrite, MissingFoldersFailOrAreCreatedAsAsked) {
  const fs::path folder = freshFolder("folders");
  const std::string nested = (folder / "a" / "b" / "report.md").string();
  EXPECT_THROW(writeTextAtomically(nested, "x"), std::runtime_error);
  EXPECT_FALSE(fs::exists(folder / "a"));
  writeTextAtomically(nested, "x", MissingFolder::create);
  EXPECT_EQ(slurp(nested), "x");
  // A folder that cannot be made (a file is in the way) is named in the error.
  std::ofstream(folder / "blocker") << "x";
  const std::string e = errorOf(
      [&] { writeTextAtomically((folder / "blocker" / "flowRule").string(), "y", MissingFolder::create); });
  EXPECT_NE(e.find("blocker"), std::string::npos) << e;
  fs::remove_all(folder);
}
