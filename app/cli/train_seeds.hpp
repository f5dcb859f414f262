#pragma once
// `sfgm train ... --seeds 1-8 --out P`: independent trainings, one per seed, run as separate
// `sfgm train ... --seed S --out P.seedS` processes on all cores. Each is the single-seed run
// of the same command, so its outputs are those of that run, byte for byte.
#include <string>
#include <vector>

namespace sfgm::cli {

// "1-8", "3" or "1,4,9-12" -> the seeds in that order (each at most once); throws
// std::runtime_error naming the text when it is not such a list (or holds more than 256).
std::vector<unsigned long long> parse_seed_list(const std::string& text);

// The output of seed `seed` for --out `out`: "a/b.policy" -> "a/b.seed3.policy", "a/b" -> "a/b.seed3".
std::string seed_output(const std::string& out, unsigned long long seed);

// Runs this process's command once per seed (its --seeds, --seed and --out replaced), `jobs`
// at a time; returns 0 when every run succeeded, else the first failing run's status.
int run_seeds(const std::vector<unsigned long long>& seeds, const std::string& out, int jobs);

}  // namespace sfgm::cli
