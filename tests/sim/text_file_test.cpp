#include "sim/text_file.h"

#include <filesystem>

#include <gtest/gtest.h>

namespace posebench::sim {
namespace {

namespace fs = std::filesystem;

TEST(TextFileTest, WritesWholeAndReadsBack) {
  const fs::path dir = fs::temp_directory_path() / "posebench_text_file_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "table.inc").string();
  std::string error, text;
  ASSERT_TRUE(WriteTextFile(path, "first\n", &error)) << error;
  ASSERT_TRUE(WriteTextFile(path, "second\nline\n", &error)) << error;  // replaces it
  ASSERT_TRUE(ReadTextFile(path, &text, &error)) << error;
  EXPECT_EQ(text, "second\nline\n");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  fs::remove_all(dir);
}

TEST(TextFileTest, AFileThatCannotBeWrittenIsAnErrorNamingItAndLeavesNothing) {
  const std::string path = "/nonexistent-posebench-folder/table.inc";
  std::string error;
  EXPECT_FALSE(WriteTextFile(path, "x", &error));
  EXPECT_NE(error.find("/nonexistent-posebench-folder/table.inc.tmp: cannot write"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(path));
  std::string text;
  EXPECT_FALSE(ReadTextFile("/nonexistent-posebench-folder/none.txt", &text, &error));
  EXPECT_NE(error.find("no such file"), std::string::npos) << error;
}

}  // namespace
}  // namespace posebench::sim
