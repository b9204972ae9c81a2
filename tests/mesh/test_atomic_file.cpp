// AtomicFile: the target appears only on commit, whole; an abandoned or failed write leaves nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "mesh/atomic_file.h"
#include "mesh/errors.h"
#include "test_util.h"

namespace hcut::test {
namespace {

int files_in(const std::string& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) ++n, (void)e;
  return n;
}

TEST(AtomicFile, TargetAppearsOnlyOnCommit) {
  TempDir dir;
  const std::string path = dir.file("out.txt");
  write_file(path, "old");
  {
    AtomicFile f(path);
    f.write("new ", 4);
    f.write("text", 4);
    EXPECT_EQ(read_file(path), "old");  // not replaced before commit
    EXPECT_EQ(files_in(dir.path()), 2);  // the target and the temporary file
    f.commit();
  }
  EXPECT_EQ(read_file(path), "new text");
  EXPECT_EQ(files_in(dir.path()), 1);
}

TEST(AtomicFile, AbandonedWriteLeavesNothing) {
  TempDir dir;
  {
    AtomicFile f(dir.file("never.txt"));
    f.write("partial", 7);
  }  // destroyed without commit, as when an exception unwinds
  EXPECT_EQ(files_in(dir.path()), 0);
}

TEST(AtomicFile, FailuresNameThePath) {
  TempDir dir;
  const std::string missing = dir.file("no/such/folder/x.txt");
  try {
    AtomicFile f(missing);
    FAIL() << "a missing folder should fail";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing + ": cannot write"), std::string::npos) << e.what();
  }
  EXPECT_THROW(AtomicFile(dir.path().string() + "/"), InputError);  // names no file
  // Renaming onto a folder fails at commit, and the temporary file goes.
  std::filesystem::create_directory(dir.file("taken"));
  {
    AtomicFile f(dir.file("taken"));
    f.write("x", 1);
    EXPECT_THROW(f.commit(), InputError);
  }
  EXPECT_EQ(files_in(dir.path()), 1);  // only the folder
}

}  // namespace
}  // namespace hcut::test
