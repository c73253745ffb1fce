// write_file_atomic and read_file (aclight/file_io.hpp): a writer replaces the file whole or not
// at all, two writers racing on one path never mix or lose a write, and nothing is left beside
// the target.
#include "aclight/file_io.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

std::vector<std::uint8_t> filled(std::size_t n, std::uint8_t v) {
  return std::vector<std::uint8_t>(n, v);
}

TEST(FileIo, WritesAndReadsBack) {
  test::TempDir dir;
  const std::string path = dir.file("a.bin");
  ASSERT_TRUE(write_file_atomic(path, filled(1000, 7)).ok());
  auto back = read_file(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, filled(1000, 7));
  // Replacing with a shorter file leaves nothing of the longer one.
  ASSERT_TRUE(write_file_atomic(path, filled(3, 9)).ok());
  EXPECT_EQ(*read_file(path), filled(3, 9));
  EXPECT_EQ(dir.names(), std::vector<std::string>{"a.bin"});
}

TEST(FileIo, ErrorsNameThePath) {
  test::TempDir dir;
  const std::string path = dir.file("no/such/dir/a.bin");
  const Status st = write_file_atomic(path, filled(4, 1));
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error().code, ErrorCode::kIo);
  EXPECT_NE(st.error().message.find(path), std::string::npos) << st.error().message;
  const auto missing = read_file(dir.file("missing.bin"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("missing.bin"), std::string::npos);
  // A directory opens as a stream on Linux and would "size" as a huge number (issue 15: the
  // CLI's std::bad_alloc): refused by name instead.
  const auto directory = read_file(dir.file(""));
  ASSERT_FALSE(directory.ok());
  EXPECT_EQ(directory.error().code, ErrorCode::kIo);
  EXPECT_NE(directory.error().message.find(": is a directory, not a file"), std::string::npos)
      << directory.error().message;
  const auto device = read_file("/dev/null");
  ASSERT_FALSE(device.ok());
  EXPECT_EQ(device.error().message, "/dev/null: not a regular file");
}

// Two writers, each replacing the same file many times with its own large contents: every write
// succeeds, the file is always one writer's whole contents (never a mix, never short), and no
// temporary file is left. A fixed `path + ".tmp"` fails this: one writer's rename takes the
// other's half-written temporary file, or finds it gone.
TEST(FileIo, ConcurrentWritersEachReplaceTheFileWhole) {
  test::TempDir dir;
  const std::string path = dir.file("shared.bin");
  const std::vector<std::uint8_t> a = filled(1 << 20, 0xAA), b = filled((1 << 20) + 1, 0xBB);
  constexpr int kWrites = 40;
  std::vector<Status> results_a, results_b;
  auto writer = [&](const std::vector<std::uint8_t>& bytes, std::vector<Status>& results) {
    for (int i = 0; i < kWrites; ++i) results.push_back(write_file_atomic(path, bytes));
  };
  std::thread ta(writer, std::cref(a), std::ref(results_a));
  std::thread tb(writer, std::cref(b), std::ref(results_b));
  // Meanwhile the file, once it exists, is always one whole version.
  for (int i = 0; i < 200; ++i) {
    auto now = read_file(path);
    if (!now.ok()) continue;  // not written yet
    EXPECT_TRUE(*now == a || *now == b) << "a mixed or partial file of " << now->size() << " bytes";
  }
  ta.join();
  tb.join();
  for (const Status& s : results_a) EXPECT_TRUE(s.ok()) << s.error().message;
  for (const Status& s : results_b) EXPECT_TRUE(s.ok()) << s.error().message;
  const auto last = read_file(path);
  ASSERT_TRUE(last.ok());
  EXPECT_TRUE(*last == a || *last == b);
  EXPECT_EQ(dir.names(), std::vector<std::string>{"shared.bin"});
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
