// The one file writer: atomic replacement of regular files, symlinks to files followed, symlinks to
// nothing refused, devices and FIFOs written directly and never replaced, folders refused, nothing
// left behind on failure.

#include "auv/io/files.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "auv/fields.hpp"
#include "test_dir.hpp"

namespace {

namespace fs = std::filesystem;
using auv::test::TestPath;

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int FilesIn(const std::string& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.exists() ? 1 : 0;
  return n;
}

TEST(FilesTest, ARegularFileIsReplacedWholeAndNoTemporaryRemains) {
  const std::string p = TestPath("out.txt");
  std::ofstream(p) << "old";
  auv::io::WriteOutput(p, "new content");
  EXPECT_EQ(Slurp(p), "new content");
  EXPECT_EQ(FilesIn(auv::test::TestDir()), 1);
}

TEST(FilesTest, AnOutputAbandonedBeforeCommitLeavesTheOldFile) {
  const std::string p = TestPath("keep.txt");
  std::ofstream(p) << "old";
  {
    auv::io::OutputFile out(p);
    out.Write("half-written");
  }  // destroyed without Commit()
  EXPECT_EQ(Slurp(p), "old");
  EXPECT_EQ(FilesIn(auv::test::TestDir()), 1);
}

TEST(FilesTest, ASymlinkIsFollowedAndStaysALink) {
  const std::string target = TestPath("target.txt"), link = TestPath("link.txt");
  std::ofstream(target) << "old";
  fs::create_symlink(target, link);
  auv::io::WriteOutput(link, "through the link");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(Slurp(target), "through the link");
}

// a dangling or looping link is refused as an output, by the check and by the writer: it is
// neither replaced by a regular file nor followed to create a file where it points
TEST(FilesTest, ASymlinkToNothingIsRefusedAndStaysALink) {
  const std::string dangling = TestPath("dangling.json"), loop_a = TestPath("a.json"), loop_b = TestPath("b.json");
  fs::create_symlink(TestPath("no/such/x.json"), dangling);
  fs::create_symlink(TestPath("missing.json"), TestPath("to_missing.json"));
  fs::create_symlink(loop_b, loop_a);
  fs::create_symlink(loop_a, loop_b);
  for (const std::string& link : {dangling, TestPath("to_missing.json"), loop_a}) {
    try {
      auv::io::CheckOutputPath("--report", link);
      ADD_FAILURE() << "no error for " << link;
    } catch (const auv::ConfigError& e) {
      EXPECT_EQ(e.path(), "--report");
      EXPECT_EQ(e.value(), link);
      EXPECT_NE(e.rule().find("symbolic link to nothing"), std::string::npos) << e.what();
    }
    EXPECT_THROW(auv::io::WriteOutput(link, "x"), auv::ConfigError) << link;
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link))) << link;
  }
  EXPECT_FALSE(fs::exists(fs::symlink_status(TestPath("missing.json"))));
  int links = 0, others = 0;  // no file was created beside the links (no temporary file either)
  for (const auto& e : fs::directory_iterator(auv::test::TestDir())) ++(e.is_symlink() ? links : others);
  EXPECT_EQ(links, 4);
  EXPECT_EQ(others, 0);
}

TEST(FilesTest, ACharacterDeviceIsWrittenNotReplaced) {
  auv::io::CheckOutputPath("--report", "/dev/null");
  auv::io::WriteOutput("/dev/null", "discarded");
  EXPECT_EQ(fs::status("/dev/null").type(), fs::file_type::character);
}

TEST(FilesTest, AFifoIsWrittenDirectly) {
  const std::string fifo = TestPath("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string read;
  std::thread reader([&] { read = Slurp(fifo); });
  auv::io::WriteOutput(fifo, "through the pipe");
  reader.join();
  EXPECT_EQ(read, "through the pipe");
  EXPECT_EQ(fs::status(fifo).type(), fs::file_type::fifo);
}

TEST(FilesTest, AFolderOrAMissingFolderIsBadInputNamingTheOption) {
  try {
    auv::io::CheckOutputPath("--log", auv::test::TestDir());
    FAIL();
  } catch (const auv::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--log"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is a folder"), std::string::npos) << e.what();
  }
  EXPECT_THROW(auv::io::CheckOutputPath("--log", TestPath("no/such/folder/x.csv")), auv::ConfigError);
}

TEST(FilesTest, OneFileForTwoOutputsOrAnOutputOverAnInputIsRefused) {
  const std::string a = TestPath("a.json"), in = TestPath("in.csv");
  std::ofstream(in) << "t\n0\n";
  EXPECT_THROW(auv::io::CheckDistinctPaths({{"--log", a}, {"--report", a}}, {}), auv::ConfigError);
  EXPECT_THROW(auv::io::CheckDistinctPaths({{"--out", in}}, {{"log", in}}), auv::ConfigError);
  // the same file by another spelling
  EXPECT_THROW(auv::io::CheckDistinctPaths({{"--out", auv::test::TestDir() + "/./in.csv"}}, {{"log", in}}),
               auv::ConfigError);
  EXPECT_NO_THROW(auv::io::CheckDistinctPaths({{"--log", a}, {"--report", TestPath("b.json")}}, {{"log", in}}));
  EXPECT_NO_THROW(auv::io::CheckDistinctPaths({{"--log", "/dev/null"}, {"--report", "/dev/null"}}, {}));
}

// the ConfigError ReadTextFile throws on `path` (with at most `max_bytes` read)
auv::ConfigError ReadErrorOf(const std::string& path, std::size_t max_bytes) {
  try {
    auv::io::ReadTextFile(path, "the scenario", max_bytes);
  } catch (const auv::ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << path;
  return auv::ConfigError("", "", "", "");
}

TEST(FilesTest, AnInputLargerThanTheLimitIsRefusedNamingTheFileAndTheLimit) {
  constexpr std::size_t kMiB = std::size_t{1} << 20;
  const std::string p = TestPath("big.json");
  std::ofstream(p, std::ios::binary) << std::string(kMiB, ' ');
  EXPECT_EQ(auv::io::ReadTextFile(p, "the scenario", kMiB).size(), kMiB);  // the limit itself is fine
  std::ofstream(p, std::ios::app | std::ios::binary) << ' ';
  const auv::ConfigError e = ReadErrorOf(p, kMiB);
  EXPECT_EQ(e.file(), p);
  EXPECT_EQ(e.rule(), "is larger than 1 MiB, the most auvtune reads of the scenario");
  EXPECT_NE(ReadErrorOf(p, 1000).rule().find("larger than 1000 bytes"), std::string::npos);
  // the default limit: a sparse file one byte beyond it is refused by its size, not read
  fs::resize_file(p, auv::io::kMaxInputBytes + 1);
  try {
    auv::io::ReadTextFile(p);
    ADD_FAILURE() << "a file beyond kMaxInputBytes was read";
  } catch (const auv::ConfigError& err) {
    EXPECT_EQ(err.rule(), "is larger than 1 GiB, the most auvtune reads of file");
  }
}

TEST(FilesTest, AnEndlessStreamIsRefusedAtTheLimitNotReadToItsEnd) {
  // /dev/zero never ends: it is read up to one byte beyond the limit for streams, then refused
  const auv::ConfigError e = ReadErrorOf("/dev/zero", auv::io::kMaxInputBytes);
  EXPECT_EQ(e.file(), "/dev/zero");
  EXPECT_EQ(e.rule(), "is larger than 64 MiB, the most auvtune reads of the scenario");
  EXPECT_NE(ReadErrorOf("/dev/zero", 65536).rule().find("larger than 65536 bytes"), std::string::npos);
}

TEST(FilesTest, ReadingAFolderOrAMissingFileIsBadInput) {
  EXPECT_THROW(auv::io::ReadTextFile(auv::test::TestDir()), auv::ConfigError);
  EXPECT_THROW(auv::io::ReadTextFile(TestPath("missing.json")), auv::ConfigError);
  std::ofstream(TestPath("x.txt")) << "abc";
  EXPECT_EQ(auv::io::ReadTextFile(TestPath("x.txt")), "abc");
}

}  // namespace
