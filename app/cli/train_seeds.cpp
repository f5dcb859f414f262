#include "app/cli/train_seeds.hpp"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <stdexcept>

namespace sfgm::cli {
namespace {

constexpr std::size_t kMaxSeeds = 256;

// Every seed --seed takes (0 .. 2^64 - 1).
unsigned long long parse_number(const std::string& text, const std::string& whole) {
  if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("--seeds: '" + whole + "' is not a seed list like 1-8 or 1,4,9-12");
  errno = 0;
  const unsigned long long seed = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE)
    throw std::runtime_error("--seeds: " + text + " in '" + whole + "' is larger than the largest seed, " +
                             std::to_string(~0ULL));
  return seed;
}

// This process's arguments, from /proc/self/cmdline (the command line as given).
std::vector<std::string> own_arguments() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::vector<std::string> args;
  for (std::string arg; std::getline(in, arg, '\0');) args.push_back(arg);
  if (args.empty()) throw std::runtime_error("--seeds: cannot read this process's command line");
  return args;
}

// The arguments without `name VALUE` / `name=VALUE`.
std::vector<std::string> without(const std::vector<std::string>& args, const std::string& name) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == name) {
      ++i;  // and its value
      continue;
    }
    if (args[i].rfind(name + "=", 0) == 0) continue;
    out.push_back(args[i]);
  }
  return out;
}

pid_t start(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    // A training must not outlive the command that started it (a kill -9 of the parent): the
    // kernel kills it when the parent goes. SIGKILL, not SIGTERM, which would make it publish
    // a checkpoint after its parent is gone. The parent may already be gone before the call.
    if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || getppid() != parent) _exit(137);
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  if (pid < 0) throw std::runtime_error("--seeds: cannot start a training process");
  return pid;
}

}  // namespace

std::vector<unsigned long long> parse_seed_list(const std::string& text) {
  std::vector<unsigned long long> seeds;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, comma - begin);
    const std::size_t dash = item.find('-');
    const unsigned long long first = parse_number(item.substr(0, dash), text);
    const unsigned long long last = dash == std::string::npos ? first : parse_number(item.substr(dash + 1), text);
    if (last < first) throw std::runtime_error("--seeds: '" + text + "' has a range that ends before it starts");
    for (unsigned long long s = first;; ++s) {
      if (std::find(seeds.begin(), seeds.end(), s) == seeds.end()) seeds.push_back(s);
      if (seeds.size() > kMaxSeeds) throw std::runtime_error("--seeds: more than 256 seeds in '" + text + "'");
      if (s == last) break;
    }
    begin = comma + 1;
  }
  return seeds;
}

std::string seed_output(const std::string& out, unsigned long long seed) {
  const std::string tag = ".seed" + std::to_string(seed);
  const std::string extension = ".policy";
  if (out.size() > extension.size() && out.compare(out.size() - extension.size(), extension.size(), extension) == 0)
    return out.substr(0, out.size() - extension.size()) + tag + extension;
  return out + tag;
}

int run_seeds(const std::vector<unsigned long long>& seeds, const std::string& out, int jobs) {
  const std::vector<std::string> base = without(without(without(own_arguments(), "--seeds"), "--seed"), "--out");
  std::map<pid_t, unsigned long long> running;
  int first_failure = 0;
  auto wait_one = [&] {
    int status = 0;
    pid_t pid;
    do pid = wait(&status);
    while (pid < 0 && errno == EINTR);  // Ctrl-C reaches the children too: they save and exit
    if (pid < 0) throw std::runtime_error("--seeds: lost a training process");
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    // One write for the whole line: the trainings write to the same stream meanwhile, and
    // std::cerr writes each piece at once (a line in pieces came out with theirs in between).
    const std::string line = "seed " + std::to_string(running[pid]) + ": " +
                             (code == 0 ? "done" : "failed, status " + std::to_string(code)) + " (" +
                             seed_output(out, running[pid]) + ")\n";
    std::cerr << line << std::flush;
    if (code != 0 && first_failure == 0) first_failure = code;
    running.erase(pid);
  };
  for (unsigned long long seed : seeds) {
    while (static_cast<int>(running.size()) >= std::max(1, jobs)) wait_one();
    std::vector<std::string> args = base;
    args.insert(args.end(), {"--seed", std::to_string(seed), "--out", seed_output(out, seed)});
    running[start(args)] = seed;
  }
  while (!running.empty()) wait_one();
  return first_failure;
}

}  // namespace sfgm::cli
