// Outputs never replace inputs, and an unwritable output is found before any work.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/base/source_dir.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/output_path.hpp"

namespace sfgm {
namespace {

namespace fs = std::filesystem;

int run(const std::string& command) {
  const int status = std::system(("{ " + command + "; } >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("sfgm-output-paths-" + std::to_string(::getpid()));
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
};

TEST(OutputPaths, RunAndTrainRefuseToOverwriteTheirScenario) {
  const Scratch s;
  const fs::path scenario = s.dir / "x.json";
  fs::copy_file(source_dir() / "scenarios" / "test_narrow.json", scenario);
  const std::string before = read_file(scenario);
  const std::string sfgm = std::string(SFGM_BIN_DIR) + "/sfgm";
  EXPECT_EQ(run(sfgm + " run " + scenario.string() + " --record " + scenario.string()), 1);
  EXPECT_EQ(
      run(sfgm + " train " + scenario.string() + " --episodes 1 --no-tune-baseline --quiet --out " + scenario.string()),
      1);
  // Also through another spelling of the same file.
  EXPECT_EQ(run("cd " + s.dir.string() + " && " + sfgm + " run x.json --record ./../" + s.dir.filename().string() +
                "/x.json"),
            1);
  EXPECT_EQ(read_file(scenario), before);
}

TEST(OutputPaths, AnUnwritableOutputIsRefusedBeforeTraining) {
  const Scratch s;
  const auto start = std::chrono::steady_clock::now();
  const std::string sfgm = std::string(SFGM_BIN_DIR) + "/sfgm";
  const std::string scenario = (source_dir() / "scenarios" / "train_indoor.json").string();
  EXPECT_EQ(
      run(sfgm + " train " + scenario + " --episodes 2000 --quiet --out " + (s.dir / "no/such/dir/p.policy").string()),
      1);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 20.0)
      << "the failure came after the training";
  try {
    check_output_path((s.dir / "missing" / "out.jsonl").string(), {scenario});
    FAIL() << "accepted a path in a missing directory";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be written: no directory"), std::string::npos) << e.what();
  }
}

// Found by a hostile review: a directory given where a file is written was found only after
// the whole run; a file name with a line break could forge a "FILE: OK" line.
TEST(OutputPaths, ADirectoryGivenAsAnOutputFileIsRefusedBeforeAnyWork) {
  const Scratch s;
  const std::string sfgm = std::string(SFGM_BIN_DIR) + "/sfgm";
  const std::string scenario = (source_dir() / "scenarios" / "test_narrow.json").string();
  const std::string log = (s.dir / "log").string();
  fs::create_directories(s.dir / "d");
  const auto start = std::chrono::steady_clock::now();
  for (const std::string& out : {(s.dir / "d").string(), (s.dir / "d").string() + "/"}) {
    EXPECT_EQ(
        run(sfgm + " train " + scenario + " --episodes 2000 --no-tune-baseline --quiet --out " + out + " 2>" + log), 1);
    EXPECT_NE(read_file(log).find("is a directory; give a file name"), std::string::npos) << read_file(log);
    EXPECT_EQ(run(sfgm + " run " + scenario + " --record " + out + " 2>" + log), 1);
    EXPECT_NE(read_file(log).find("is a directory; give a file name"), std::string::npos) << read_file(log);
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 15.0);
  EXPECT_TRUE(fs::is_empty(s.dir / "d"));
  std::ofstream(s.dir / "file") << "x";
  EXPECT_EQ(run(sfgm + " generate corridor --count 1 --out " + (s.dir / "file").string() + " 2>" + log), 1);
  EXPECT_NE(read_file(log).find("cannot be used as the output directory"), std::string::npos) << read_file(log);
}

TEST(OutputPaths, AFileNameCannotForgeAValidateLine) {
  const Scratch s;
  const fs::path forged = s.dir / "x\nFAKE: OK.json";
  fs::copy_file(source_dir() / "scenarios" / "test_narrow.json", forged);
  const std::string out = (s.dir / "out").string();
  EXPECT_EQ(run(std::string(SFGM_BIN_DIR) + "/sfgm validate '" + forged.string() + "' >" + out), 0);
  const std::string text = read_file(out);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_NE(text.find("x\\nFAKE: OK.json: OK"), std::string::npos) << text;
}

TEST(OutputPaths, EvaluateRefusesThePolicyGivenTwice) {
  const Scratch s;
  const std::string policy = (source_dir() / "assets" / "ql-sfgm.policy").string();
  const std::string log = (s.dir / "log").string();
  EXPECT_EQ(
      run(std::string(SFGM_BIN_DIR) + "/sfgm evaluate " + (source_dir() / "scenarios" / "test_narrow.json").string() +
          " --policies " + policy + " " + policy + " --trials 1 --out " + (s.dir / "e").string() + " 2>" + log),
      1);
  EXPECT_NE(read_file(log).find("give each policy once"), std::string::npos) << read_file(log);
  EXPECT_FALSE(fs::exists(s.dir / "e"));
}

// A rename cannot replace a mount point (EBUSY), so a set published there failed only after
// the whole evaluation; a dangling link was replaced by the file, or failed at the end.
TEST(OutputPaths, MountPointsAndDanglingLinksAreToldApart) {
  const Scratch s;
  EXPECT_TRUE(is_mount_point("/"));
  EXPECT_FALSE(is_mount_point(s.dir));
  std::ofstream(s.dir / "file") << "x";
  EXPECT_FALSE(is_mount_point(s.dir / "file"));
  EXPECT_FALSE(is_mount_point(s.dir / "missing"));
  fs::create_symlink(s.dir / "file", s.dir / "link");
  fs::create_symlink(s.dir / "missing", s.dir / "dangling");
  EXPECT_NO_THROW(check_not_dangling(s.dir / "link"));
  EXPECT_NO_THROW(check_not_dangling(s.dir / "file"));
  EXPECT_NO_THROW(check_not_dangling(s.dir / "missing"));
  try {
    check_output_path((s.dir / "dangling").string(), {});
    FAIL() << "accepted a dangling link";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("is a symbolic link to " + (s.dir / "missing").string() + ", which does not"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(s.dir / "missing"));
}

}  // namespace
}  // namespace sfgm
