// `sfgm train --seeds`: independent trainings in parallel processes, each writing the same
// files, byte for byte, as the single-seed run of the same command.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/base/source_dir.hpp"
#include "core/io/json_reader.hpp"
#include "tests/support/cli_run.hpp"

namespace sfgm {
namespace {

std::string contents(const std::filesystem::path& file) { return read_text_file(file.string(), std::size_t{64} << 20); }

class TrainSeeds : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("sfgm_train_seeds_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            std::to_string(reinterpret_cast<std::uintptr_t>(this)));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string command(const std::string& tail) const {
    return "train " + (source_dir() / "scenarios" / "train_narrow.json").string() + " " +
           (source_dir() / "scenarios" / "train_outdoor.json").string() + " --episodes 6 --no-tune-baseline --quiet " +
           tail;
  }
  std::filesystem::path dir_;
};

TEST_F(TrainSeeds, EachSeedsFilesAreThoseOfItsSingleSeedRun) {
  const test::CliResult many =
      test::run_sfgm(command("--seeds 2-4 --jobs 2 --out " + (dir_ / "p.policy").string()), 300);
  ASSERT_EQ(many.exit_code, 0) << many.out;
  for (int seed : {2, 3, 4}) {
    const std::filesystem::path single = dir_ / ("single" + std::to_string(seed) + ".policy");
    const test::CliResult one =
        test::run_sfgm(command("--seed " + std::to_string(seed) + " --out " + single.string()), 300);
    ASSERT_EQ(one.exit_code, 0) << one.out;
    const std::filesystem::path parallel = dir_ / ("p.seed" + std::to_string(seed) + ".policy");
    ASSERT_TRUE(std::filesystem::exists(parallel)) << many.out;
    EXPECT_EQ(contents(parallel), contents(single)) << "seed " << seed;
    EXPECT_EQ(contents(parallel.string() + ".curve.csv"), contents(single.string() + ".curve.csv")) << seed;
    EXPECT_NE(many.out.find("seed " + std::to_string(seed) + ": done"), std::string::npos) << many.out;
  }
  // Different seeds, different policies.
  EXPECT_NE(contents(dir_ / "p.seed2.policy"), contents(dir_ / "p.seed3.policy"));
}

// --seeds takes every seed --seed takes, the largest included.
TEST_F(TrainSeeds, TheLargestSeedIsASeed) {
  const test::CliResult r = test::run_sfgm(
      "train " + (source_dir() / "scenarios" / "train_narrow.json").string() +
          " --episodes 1 --no-tune-baseline --quiet --seeds 18446744073709551615 --out " + (dir_ / "p.policy").string(),
      120);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "p.seed18446744073709551615.policy")) << r.out;
}

TEST_F(TrainSeeds, RefusesABadListAndSeedWithSeeds) {
  for (const char* bad : {"8-1", "x", "1-", ",", "1-1000"}) {
    const test::CliResult r =
        test::run_sfgm(command(std::string("--seeds ") + bad + " --out " + (dir_ / "p").string()), 60);
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_NE(r.out.find("--seeds"), std::string::npos) << bad << ": " << r.out;
  }
  const test::CliResult empty = test::run_sfgm(command("--seeds '' --out " + (dir_ / "p").string()), 60);
  EXPECT_NE(empty.exit_code, 0);
  EXPECT_NE(empty.out.find("--seeds"), std::string::npos) << empty.out;
  EXPECT_NE(empty.out.find("an empty list"), std::string::npos) << empty.out;
  const test::CliResult over =
      test::run_sfgm(command("--seeds 18446744073709551616 --out " + (dir_ / "p").string()), 60);
  EXPECT_NE(over.exit_code, 0);
  EXPECT_NE(over.out.find("larger than the largest seed, 18446744073709551615"), std::string::npos) << over.out;
  const test::CliResult both = test::run_sfgm(command("--seed 1 --seeds 1-2 --out " + (dir_ / "p").string()), 60);
  EXPECT_NE(both.exit_code, 0);
  EXPECT_NE(both.out.find("--seed and --seeds"), std::string::npos) << both.out;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "p.seed1"));
}

}  // namespace
}  // namespace sfgm
