// Every numeric option of every `sfgm` subcommand refuses values out of its range with one
// short line naming the option and the range; special files stop at the size limit.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/base/source_dir.hpp"
#include "tests/support/cli_run.hpp"

namespace {

namespace fs = std::filesystem;

using Result = sfgm::test::CliResult;
Result run(const std::string& args) { return sfgm::test::run_sfgm(args, 20); }

std::string scenario() { return (sfgm::source_dir() / "scenarios" / "test_narrow.json").string(); }
std::string policy() { return (sfgm::source_dir() / "assets" / "ql-sfgm.policy").string(); }
std::string scratch() {
  return (fs::temp_directory_path() / ("sfgm-cli-ranges-" + std::to_string(::getpid()))).string();
}

struct Case {
  std::string command, option, value, range;  // range: the text the message must hold
};

TEST(CliRanges, EveryNumericOptionIsRefusedOutOfRangeWithAShortMessage) {
  const std::string train = "train " + scenario() + " --out " + scratch() + "/p.policy";
  const std::string evaluate = "evaluate " + scenario() + " --policy " + policy() + " --out " + scratch() + "/e";
  const std::vector<Case> cases = {
      {evaluate, "--trials", "0", "from 1 to 1000"},
      {evaluate, "--trials", "1e9", "from 1 to 1000"},
      {evaluate, "--trials", "1000000000", "from 1 to 1000"},
      {evaluate, "--threads", "-2", "from 1 to 256"},
      {evaluate, "--seed", "-1", "from 0 to 18446744073709551615"},
      {train, "--episodes", "0", "from 1 to 100000000"},
      {train, "--episodes", "1e9", "from 1 to 100000000"},
      {train, "--checkpoint-every", "-3", "from 0 to 100000000"},
      {train, "--tune-candidates", "-5", "from 0 to 100000"},
      {train, "--tune-rounds", "-1", "from 0 to 100000"},
      {train, "--tune-budget", "0", "from 1 to 1000000"},
      {train, "--tune-episodes", "1e6", "from 1 to 1000"},
      {train, "--tune-max-episodes", "-1", "from 0 to 1000000"},
      {train, "--trusted-updates", "1000", "from 1 to 255"},
      {train, "--learning-rate", "-1", "from 1e-09 to 1"},
      {train, "--discount", "2", "from 0 to 1"},
      {train, "--epsilon-decay", "0", "from 1e-09 to 1"},
      {train, "--epsilon-min", "nan", "from 0 to 1"},
      {train, "--blend-time", "1e999", "from 0 to 1000"},
      {train, "--per-family", "0", "from 1 to 10000"},
      {train, "--validate-every", "0", "from 1 to 100000000"},
      {train, "--validate-trials", "2.5", "from 1 to 1000"},
      {train, "--threads", "0", "from 1 to 256"},
      {train, "--seed", "5abc", "from 0 to 18446744073709551615"},
      {train, "--generate-seed", "-7", "from 0 to 18446744073709551615"},
      {"run " + scenario(), "--seed", "1.5", "from 0 to 18446744073709551615"},
      {"bench " + scenario(), "--seconds", "0", "from 0.001 to 3600"},
      {"bench " + scenario(), "--seconds", "1e300", "from 0.001 to 3600"},
      {"generate corridor --out " + scratch() + "/g", "--count", "0", "from 1 to 10000"},
      {"generate corridor --out " + scratch() + "/g", "--seed", "x", "from 0 to 18446744073709551615"},
  };
  for (const Case& c : cases) {
    const auto start = std::chrono::steady_clock::now();
    const Result r = run(c.command + " " + c.option + " " + c.value);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string first_line = r.out.substr(0, r.out.find('\n'));
    EXPECT_NE(r.exit_code, 0) << c.option << " " << c.value << ": " << r.out;
    EXPECT_EQ(first_line.rfind(c.option + ": must be", 0), 0u) << c.option << " " << c.value << ": " << r.out;
    EXPECT_NE(first_line.find(c.range), std::string::npos) << c.option << " " << c.value << ": " << r.out;
    EXPECT_LT(first_line.size(), 120u) << first_line;
    EXPECT_EQ(r.out.find("bad_alloc"), std::string::npos) << r.out;
    EXPECT_LT(s, 10.0) << c.option << " " << c.value << " did work before refusing";
  }
  EXPECT_FALSE(fs::exists(scratch()));  // nothing was written
}

TEST(CliRanges, ValidateStopsAtTheSizeLimitOnSpecialAndHugeFiles) {
  fs::create_directories(scratch());
  const std::string fifo = scratch() + "/fifo", huge = scratch() + "/huge.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  {
    FILE* f = std::fopen(huge.c_str(), "w");
    std::fclose(f);
  }
  fs::resize_file(huge, 9u << 20);  // sparse: 9 MiB of zero bytes
  const Result zero = run("validate /dev/zero");
  EXPECT_EQ(zero.exit_code, 1) << zero.out;
  EXPECT_NE(zero.out.find("/dev/zero: larger than the limit of 8 MiB"), std::string::npos) << zero.out;
  const Result big = run("validate " + huge);
  EXPECT_EQ(big.exit_code, 1) << big.out;
  EXPECT_NE(big.out.find("huge.json: larger than the limit of 8 MiB"), std::string::npos) << big.out;
  // A FIFO nobody writes to is read as empty, not waited on forever (timeout 20 s: exit 124).
  const Result pipe = run("validate " + fifo);
  EXPECT_EQ(pipe.exit_code, 1) << pipe.out;
  EXPECT_NE(pipe.out.find(fifo), std::string::npos) << pipe.out;
  fs::remove_all(scratch());
}

}  // namespace
