// rib::filters::find_in_dirs and find_on_search_path: the one file lookup behind ReadArchive,
// ##Include, ribfilter's dependency listing and render's shader, texture and archive paths.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "rib/filters/search_path.h"

namespace {

namespace fs = std::filesystem;
using rib::filters::find_in_dirs;
using rib::filters::find_on_search_path;

class SearchPath : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("ribkit_search_path_" + std::to_string(::getpid()));
    fs::create_directories(root_ / "a");
    fs::create_directories(root_ / "b");
    fs::create_directories(root_ / "b" / "dir.sl");
    touch(root_ / "a" / "both.rib");
    touch(root_ / "b" / "both.rib");
    touch(root_ / "b" / "plastic.slx");
    touch(root_ / "a" / "plastic");
  }
  void TearDown() override { fs::remove_all(root_); }
  static void touch(const fs::path& p) { std::ofstream(p) << "#\n"; }
  std::string in(const char* dir) const { return (root_ / dir).string(); }
  fs::path root_;
};

TEST_F(SearchPath, DirectoriesInOrderFirstMatchWins) {
  EXPECT_EQ(find_in_dirs("both.rib", {in("b"), in("a")}), (root_ / "b" / "both.rib").string());
  EXPECT_EQ(find_in_dirs("both.rib", {in("a"), in("b")}), (root_ / "a" / "both.rib").string());
  EXPECT_EQ(find_in_dirs("none.rib", {in("a"), in("b")}), "");
  EXPECT_EQ(find_in_dirs("", {in("a")}), "");
}

TEST_F(SearchPath, ExtensionsAfterTheBareNameInEachDirectory) {
  // a/plastic (bare) comes before b/plastic.slx: directories first, then the candidates.
  EXPECT_EQ(find_in_dirs("plastic", {in("a"), in("b")}, {".sl", ".slx"}),
            (root_ / "a" / "plastic").string());
  EXPECT_EQ(find_in_dirs("plastic", {in("b"), in("a")}, {".sl", ".slx"}),
            (root_ / "b" / "plastic.slx").string());
  // A directory is not a file: b/dir.sl is skipped.
  EXPECT_EQ(find_in_dirs("dir", {in("b")}, {".sl"}), "");
  // A name with an extension is looked for as it is.
  EXPECT_EQ(find_in_dirs("plastic.sl", {in("b")}, {".slx"}), "");
}

TEST_F(SearchPath, AbsoluteNamesIgnoreTheDirectories) {
  const std::string abs = (root_ / "b" / "both.rib").string();
  EXPECT_EQ(find_in_dirs(abs, {in("a")}), abs);
  EXPECT_EQ(find_in_dirs((root_ / "b" / "plastic").string(), {in("a")}, {".slx"}),
            (root_ / "b" / "plastic.slx").string());
  EXPECT_EQ(find_in_dirs((root_ / "nowhere.rib").string(), {in("a")}), "");
}

TEST_F(SearchPath, IncludingDirectoryBeforeThePath) {
  const std::string path = in("a") + ":" + in("b");
  EXPECT_EQ(find_on_search_path("both.rib", path, in("b")), (root_ / "b" / "both.rib").string());
  EXPECT_EQ(find_on_search_path("both.rib", path), (root_ / "a" / "both.rib").string());
  EXPECT_EQ(find_on_search_path("plastic.slx", path, in("a")),
            (root_ / "b" / "plastic.slx").string());
}

}  // namespace
