// Output sets written as one unit: `evaluate --out DIR` and `train --out P` leave the old
// complete set or the new complete set after a failure part-way or a kill, and no
// temporary behind (core/io/output_set.hpp).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "core/base/source_dir.hpp"
#include "core/io/atomic_file.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/output_set.hpp"
#include "core/io/policy_io.hpp"

namespace sfgm {
namespace {

namespace fs = std::filesystem;

int shell(const std::string& command) {
  const int status = std::system(("{ " + command + "; } >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("sfgm-output-sets-" + std::to_string(::getpid()));
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
};

const std::string sfgm = std::string(SFGM_BIN_DIR) + "/sfgm";
std::string scenario(const std::string& name) { return (source_dir() / "scenarios" / (name + ".json")).string(); }
std::string shipped_policy() { return (source_dir() / "assets" / "ql-sfgm.policy").string(); }

// Every file under `dir` (names and contents), to compare a set before and after.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = read_file(e.path());
  return out;
}

int temporaries(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    n += e.path().filename().string().find(".tmp") != std::string::npos ? 1 : 0;
  return n;
}

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

int staging_dirs(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    n += e.path().filename().string().find(kStagingSuffix) != std::string::npos ? 1 : 0;
  return n;
}

struct Stopped {
  int exit_code = -1;  // -1: ended by a signal (it came before the handler was installed)
  std::string stderr_text;
};

// Runs `args` with stderr to a file and sends `signal_number` after `delay`.
Stopped run_and_signal(std::vector<std::string> args, int signal_number, std::chrono::milliseconds delay,
                       const fs::path& stderr_file) {
  const pid_t child = ::fork();
  if (child == 0) {
    const int fd = ::open(stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, STDERR_FILENO);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(sfgm.c_str(), argv.data());
    ::_exit(127);
  }
  std::this_thread::sleep_for(delay);
  ::kill(child, signal_number);
  int status = 0;
  ::waitpid(child, &status, 0);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_file(stderr_file)};
}

TEST(OutputSets, AnEvaluationThatFailsPartWayLeavesTheOldSetAndNoTemporary) {
  const Scratch s;
  const fs::path out = s.dir / "eval";
  const std::string args = " --policy " + shipped_policy() + " --no-random-levels --out " + out.string();
  ASSERT_EQ(shell(sfgm + " evaluate " + scenario("test_narrow") + " --trials 1" + args), 0);
  std::ofstream(out / "notes.txt") << "mine\n";
  const auto before = snapshot(out);
  ASSERT_TRUE(before.count("report.md") && before.count("trials.csv") && before.count("test_narrow.svg"));
  // The small files fit under the 24 KiB limit, the figures do not: the failure is mid-set.
  EXPECT_EQ(shell("trap '' XFSZ; ulimit -f 24; " + sfgm + " evaluate " + scenario("test_narrow") + " " +
                  scenario("test_outdoor") + " --trials 2" + args),
            1);
  EXPECT_EQ(snapshot(out), before);
  EXPECT_EQ(temporaries(s.dir), 0);
  // A complete new set replaces the old, and the user's own file stays.
  ASSERT_EQ(shell(sfgm + " evaluate " + scenario("test_outdoor") + " --trials 1" + args), 0);
  const auto after = snapshot(out);
  EXPECT_EQ(after.count("test_narrow.svg"), 0u) << "a figure of the earlier set was carried over";
  EXPECT_EQ(after.count("test_outdoor.svg"), 1u);
  EXPECT_EQ(after.at("notes.txt"), "mine\n");
  EXPECT_EQ(after.at("trials.csv").find("test_narrow"), std::string::npos);
  EXPECT_NE(after.at("trials.csv").find("test_outdoor"), std::string::npos);
  EXPECT_EQ(temporaries(s.dir), 0);
}

TEST(OutputSets, EvaluateRefusesAFolderOfOtherThingsBeforeAnyWork) {
  const Scratch s;
  std::ofstream(s.dir / "keep.txt") << "x";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(shell(sfgm + " evaluate " + scenario("test_narrow") + " --policy " + shipped_policy() +
                  " --trials 30 --out " + s.dir.string()),
            1);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
  EXPECT_TRUE(fs::exists(s.dir / "keep.txt"));
  EXPECT_FALSE(fs::exists(s.dir / "report.md"));
  // A file given as the output directory is refused, not replaced.
  const fs::path file = s.dir / "keep.txt";
  EXPECT_EQ(shell(sfgm + " evaluate " + scenario("test_narrow") + " --policy " + shipped_policy() +
                  " --trials 30 --out " + file.string()),
            1);
  EXPECT_EQ(read_file(file), "x");
  EXPECT_EQ(temporaries(s.dir), 0);
}

TEST(OutputSets, EvaluateRefusesAScenarioGivenTwice) {
  const Scratch s;
  fs::create_directories(s.dir / "copy");
  fs::copy_file(scenario("test_narrow"), s.dir / "copy" / "test_narrow.json");
  for (const std::string& second : {scenario("test_narrow"), (s.dir / "copy" / "test_narrow.json").string()}) {
    const std::string log = (s.dir / "log").string();
    EXPECT_EQ(shell(sfgm + " evaluate " + scenario("test_narrow") + " " + second + " --policy " + shipped_policy() +
                    " --trials 1 --out " + (s.dir / "eval").string() + " 2>" + log),
              1);
    EXPECT_NE(read_file(log).find("give each scenario once"), std::string::npos) << read_file(log);
    EXPECT_FALSE(fs::exists(s.dir / "eval"));
  }
}

// /proc takes no new files, even from root (for whom access(W_OK) says yes).
TEST(OutputSets, AnUnwritablePlaceIsFoundBeforeAnyWork) {
  const Scratch s;
  const std::string log = (s.dir / "log").string();
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(shell(sfgm + " evaluate " + scenario("test_narrow") + " --policy " + shipped_policy() +
                  " --trials 1000 --out /proc/sfgm-report 2>" + log),
            1);
  EXPECT_NE(read_file(log).find("/proc/sfgm-report"), std::string::npos) << read_file(log);
  EXPECT_EQ(
      shell(sfgm + " train " + scenario("test_narrow") + " --episodes 100000 --quiet --out /proc/p.policy 2>" + log),
      1);
  EXPECT_NE(read_file(log).find("/proc/p.policy: cannot be written"), std::string::npos) << read_file(log);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 15.0);
}

TEST(OutputSets, ATrainingThatFailsPartWayLeavesTheOldPolicyWithItsCurve) {
  const Scratch s;
  const std::string p = (s.dir / "p.policy").string();
  const std::string train = sfgm + " train " + scenario("test_narrow") + " --no-tune-baseline --quiet --out " + p;
  ASSERT_EQ(shell(train + " --episodes 3"), 0);
  const auto before = snapshot(s.dir);
  ASSERT_EQ(before.size(), 3u);
  // The curve files fit under the limit, the policy does not.
  EXPECT_EQ(shell("trap '' XFSZ; ulimit -f 24; " + train + " --episodes 6 --resume"), 1);
  EXPECT_EQ(snapshot(s.dir), before);
  EXPECT_EQ(temporaries(s.dir), 0);
}

// Killed at random moments while checkpointing every episode, the policy and its curve
// always describe the same episodes.
TEST(OutputSets, AKilledTrainingLeavesAPolicyAndCurveThatAgree) {
  const Scratch s;
  const std::string p = (s.dir / "p.policy").string();
  for (int round = 0; round < 6; ++round) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::execl(sfgm.c_str(), "sfgm", "train", scenario("test_narrow").c_str(), "--no-tune-baseline", "--quiet",
              "--resume", "--checkpoint-every", "1", "--episodes", "100000", "--out", p.c_str(),
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // Killed some way into checkpointing (on a busy machine the start alone takes seconds).
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(p) && std::chrono::steady_clock::now() < give_up)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(50 + 97 * round));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    // What the next run sees: a kill after the commit point is finished by it.
    recover_output_files(p);
    if (!fs::exists(p)) continue;  // killed before the first checkpoint
    const Policy policy = load_policy(p);
    EXPECT_EQ(lines(read_file(p + ".curve.csv")), policy.history.size() + 1) << "round " << round;
    EXPECT_EQ(temporaries(s.dir), 0) << "round " << round;
  }
  EXPECT_TRUE(fs::exists(p)) << "no checkpoint in 6 runs";
}

TEST(OutputSets, ASetCommittedByAKilledProcessIsFinishedByTheNextRun) {
  const Scratch s;
  const pid_t gone = ::fork();
  if (gone == 0) ::_exit(0);
  ::waitpid(gone, nullptr, 0);
  const fs::path p = s.dir / "p.policy";
  write_file_atomically(p, "old policy");
  write_file_atomically(s.dir / "p.policy.curve.csv", "old curve");
  const fs::path committed = s.dir / ("p.policy" + std::string(kStagingSuffix) + std::to_string(gone) + ".0");
  fs::create_directories(committed);
  write_file_atomically(committed / "p.policy", "new policy");  // the curve was already moved
  write_file_atomically(committed / "MANIFEST", "p.policy.curve.csv\np.policy\n");
  write_file_atomically(s.dir / "p.policy.curve.csv", "new curve");
  const fs::path unfinished = s.dir / ("p.policy" + std::string(kStagingSuffix) + std::to_string(gone) + ".1");
  fs::create_directories(unfinished);
  write_file_atomically(unfinished / "p.policy", "half");
  recover_output_files(p);
  EXPECT_EQ(read_file(p), "new policy");
  EXPECT_EQ(read_file(s.dir / "p.policy.curve.csv"), "new curve");
  EXPECT_FALSE(fs::exists(committed));
  EXPECT_FALSE(fs::exists(unfinished));
}

TEST(OutputSets, AnOutputDirectoryNotCommittedLeavesNothing) {
  const Scratch s;
  {
    OutputDirectory out(s.dir / "eval", "report.md");
    out.write("report.md", "new");
    // no commit: an exception on the way out
  }
  EXPECT_FALSE(fs::exists(s.dir / "eval"));
  EXPECT_TRUE(fs::is_empty(s.dir));
  OutputDirectory out(s.dir / "eval", "report.md");
  out.write("report.md", "one");
  out.commit();
  EXPECT_EQ(read_file(s.dir / "eval" / "report.md"), "one");
  EXPECT_EQ(temporaries(s.dir), 0);
}

// Ctrl-C stops a training after the episode it is in, with a checkpoint that resumes to the
// very policy an uninterrupted run makes, and no staging directory left behind.
TEST(OutputSets, ATrainingStoppedByCtrlCLeavesACheckpointThatResumesBitForBit) {
  const Scratch s;
  const std::string p = (s.dir / "p.policy").string(), q = (s.dir / "q.policy").string();
  Stopped stopped;
  for (int wait_ms = 1500; wait_ms <= 12000 && stopped.exit_code != 130; wait_ms *= 2)
    stopped = run_and_signal(
        {"sfgm", "train", scenario("test_narrow"), "--no-tune-baseline", "--quiet", "--episodes", "100000", "--out", p},
        SIGINT, std::chrono::milliseconds(wait_ms), s.dir / "stderr.txt");
  ASSERT_EQ(stopped.exit_code, 130) << stopped.stderr_text;
  EXPECT_NE(stopped.stderr_text.find("--resume"), std::string::npos) << stopped.stderr_text;
  EXPECT_EQ(staging_dirs(s.dir), 0);
  const std::size_t done = load_policy(p).history.size();
  ASSERT_GT(done, 0u);
  EXPECT_NE(stopped.stderr_text.find("interrupted after " + std::to_string(done) + " of 100000"), std::string::npos)
      << stopped.stderr_text;
  const std::string more = std::to_string(done + 2);
  const std::string train =
      sfgm + " train " + scenario("test_narrow") + " --no-tune-baseline --quiet --episodes " + more;
  ASSERT_EQ(shell(train + " --resume --out " + p), 0);
  ASSERT_EQ(shell(train + " --out " + q), 0);
  EXPECT_EQ(read_file(p), read_file(q));
  EXPECT_EQ(read_file(p + ".curve.csv"), read_file(q + ".curve.csv"));
}

// SIGTERM during an evaluation: the old report stays whole and nothing staged is left.
TEST(OutputSets, AnEvaluationStoppedBySigtermLeavesTheOldSet) {
  const Scratch s;
  const std::string out = (s.dir / "eval").string();
  const std::string eval = sfgm + " evaluate " + scenario("test_narrow") + " --policy " + shipped_policy();
  ASSERT_EQ(shell(eval + " --trials 1 --no-baselines --out " + out), 0);
  const auto before = snapshot(out);
  Stopped stopped;
  for (int wait_ms = 1500; wait_ms <= 12000 && stopped.exit_code != 143; wait_ms *= 2)
    stopped = run_and_signal({"sfgm", "evaluate", scenario("test_narrow"), scenario("test_indoor"), "--policy",
                              shipped_policy(), "--trials", "1000", "--threads", "1", "--out", out},
                             SIGTERM, std::chrono::milliseconds(wait_ms), s.dir / "stderr.txt");
  ASSERT_EQ(stopped.exit_code, 143) << stopped.stderr_text;
  EXPECT_NE(stopped.stderr_text.find("left as it was"), std::string::npos) << stopped.stderr_text;
  EXPECT_EQ(snapshot(out), before);
  EXPECT_EQ(staging_dirs(s.dir), 0);
}

// A training without validation after one with it: the old validation curve would sit
// beside a policy it does not describe, so the set removes it.
TEST(OutputSets, AFileOfTheSetNotWrittenThisTimeIsRemoved) {
  const Scratch s;
  const fs::path p = s.dir / "p.policy", curve = s.dir / "p.policy.curve.csv",
                 validation = s.dir / "p.policy.validation.csv";
  write_file_atomically(p, "old policy");
  write_file_atomically(curve, "old curve");
  write_file_atomically(validation, "old validation");
  OutputFiles set({p, curve, validation});
  set.write(curve, "new curve");
  set.write(p, "new policy");
  set.commit();
  EXPECT_EQ(read_file(p), "new policy");
  EXPECT_EQ(read_file(curve), "new curve");
  EXPECT_FALSE(fs::exists(validation));
  EXPECT_EQ(staging_dirs(s.dir), 0);
}

}  // namespace
}  // namespace sfgm
