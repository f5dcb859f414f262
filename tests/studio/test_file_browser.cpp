// The file browser's model on a real temporary directory tree.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "app/studio/core/file_browser.hpp"

namespace sfgm::studio {
namespace {
namespace fs = std::filesystem;

class FileBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("sfgm_file_browser_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "scenarios" / "deep");
    fs::create_directories(root_ / "Beta");
    fs::create_directories(root_ / ".hidden_dir");
    for (const char* name :
         {"b.json", "A.json", "run.jsonl", "shot.png", "notes.txt", "c.JSON", ".hidden.json", "scenarios/inner.json"})
      std::ofstream(root_ / name) << "{}";
  }
  void TearDown() override { fs::remove_all(root_); }

  static std::vector<std::string> names(const std::vector<FileEntry>& entries) {
    std::vector<std::string> out;
    for (const FileEntry& e : entries) out.push_back(e.name + (e.directory ? "/" : ""));
    return out;
  }

  fs::path root_;
  const std::vector<FileFilter> filters_{
      {"Scenarios and recordings", {".json", ".jsonl"}}, {"Scenarios", {".json"}}, {"All files", {}}};
};

TEST_F(FileBrowserTest, ListsDirectoriesFirstThenFilteredFilesSortedWithoutCase) {
  std::string error;
  const auto entries = list_directory(root_, {".json", ".jsonl"}, false, error);
  EXPECT_TRUE(error.empty());
  EXPECT_EQ(names(entries),
            (std::vector<std::string>{"Beta/", "scenarios/", "A.json", "b.json", "c.JSON", "run.jsonl"}));
}

TEST_F(FileBrowserTest, JsonFilterDoesNotLetJsonlThroughAndAllFilesShowsEverything) {
  std::string error;
  EXPECT_EQ(names(list_directory(root_, {".json"}, false, error)),
            (std::vector<std::string>{"Beta/", "scenarios/", "A.json", "b.json", "c.JSON"}));
  EXPECT_EQ(names(list_directory(root_, {}, false, error)),
            (std::vector<std::string>{"Beta/", "scenarios/", "A.json", "b.json", "c.JSON", "notes.txt", "run.jsonl",
                                      "shot.png"}));
  EXPECT_EQ(names(list_directory(root_, {".jsonl"}, true, error)),
            (std::vector<std::string>{".hidden_dir/", "Beta/", "scenarios/", "run.jsonl"}));
}

TEST_F(FileBrowserTest, MissingDirectoryReportsAnErrorAndNoEntries) {
  std::string error;
  EXPECT_TRUE(list_directory(root_ / "nope", {}, false, error).empty());
  EXPECT_NE(error.find("cannot list"), std::string::npos);
}

TEST_F(FileBrowserTest, TypedPathsResolveAgainstTheDirectoryShown) {
  EXPECT_EQ(resolve_typed_path(root_, "a.json"), root_ / "a.json");
  EXPECT_EQ(resolve_typed_path(root_, "scenarios/../b.json"), root_ / "b.json");
  EXPECT_EQ(resolve_typed_path(root_, "/tmp/x.json"), fs::path("/tmp/x.json"));
  EXPECT_EQ(resolve_typed_path(root_, "scenarios/"), root_ / "scenarios");
  EXPECT_EQ(resolve_typed_path(root_, ".."), root_.parent_path());
}

TEST_F(FileBrowserTest, ClickingADirectoryEntersItAndUpReturns) {
  FileBrowser b(root_, filters_, FileBrowser::Purpose::open);
  EXPECT_EQ(b.directory(), root_);
  ASSERT_EQ(b.entries()[1].name, "scenarios");
  b.select(b.entries()[1]);
  EXPECT_EQ(b.directory(), root_ / "scenarios");
  EXPECT_EQ(names(b.entries()), (std::vector<std::string>{"deep/", "inner.json"}));
  b.up();
  EXPECT_EQ(b.directory(), root_);
}

TEST_F(FileBrowserTest, OpenAcceptsAnExistingFileEntersATypedDirectoryAndRefusesAMissingFile) {
  FileBrowser b(root_, filters_, FileBrowser::Purpose::open);
  b.select(b.entries()[3]);  // b.json
  EXPECT_EQ(b.typed(), "b.json");
  EXPECT_EQ(b.accept(), root_ / "b.json");

  b.typed() = "scenarios/deep";
  EXPECT_EQ(b.accept(), std::nullopt);
  EXPECT_EQ(b.directory(), root_ / "scenarios" / "deep");
  EXPECT_TRUE(b.typed().empty());

  b.typed() = "../inner.json";
  EXPECT_EQ(b.accept(), root_ / "scenarios" / "inner.json");

  b.typed() = "missing.json";
  EXPECT_EQ(b.accept(), std::nullopt);
  EXPECT_NE(b.error().find("no such file"), std::string::npos);
}

TEST_F(FileBrowserTest, SaveAddsTheDefaultExtensionAndRefusesAMissingDirectory) {
  FileBrowser b(root_, {{"Scenarios", {".json"}}}, FileBrowser::Purpose::save, ".json");
  b.typed() = "new_scenario";
  EXPECT_EQ(b.accept(), root_ / "new_scenario.json");
  b.typed() = "keep.scn";
  EXPECT_EQ(b.accept(), root_ / "keep.scn");
  b.typed() = "nowhere/x.json";
  EXPECT_EQ(b.accept(), std::nullopt);
  EXPECT_NE(b.error().find("no such directory"), std::string::npos);
}

TEST_F(FileBrowserTest, ChangingTheFilterRelists) {
  FileBrowser b(root_, filters_, FileBrowser::Purpose::open);
  EXPECT_EQ(b.entries().size(), 6u);
  b.set_filter(1);
  EXPECT_EQ(b.entries().size(), 5u);
  b.set_filter(2);
  EXPECT_EQ(b.entries().size(), 8u);
  b.set_filter(99);  // clamped to the last
  EXPECT_EQ(b.filter_index(), 2u);
}

}  // namespace
}  // namespace sfgm::studio
