#pragma once
// The policy file (docs/LEARNING.md, "Policy file"): a text first line
//   SFGM-POLICY <version> <header bytes> <payload bytes> <FNV-1a 64 of header+payload, hex>
// then a JSON header (training configuration, seed, scenarios, training progress, the tuned
// baseline) and a binary payload with the Q values and update counts of the visited states only. Written
// atomically; corrupt, truncated or mismatched files are refused with a PolicyError that
// names the file and what is wrong. The checksum detects corruption (a
// damaged or truncated copy); it is no authentication: anyone can write a matching one.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/base/fnv1a.hpp"
#include "core/io/json_reader.hpp"
#include "core/learn/policy.hpp"

namespace sfgm {

// 2: update counts per entry and the averaging/trust settings (version 1 policies must be retrained).
constexpr int kPolicyVersion = 2;

// A refused policy file: the reader's FileError (file, and for the JSON header line, column
// and key of each problem).
using PolicyError = FileError;

// The file of the trainer's policy with `tuned` as its tuned baseline, written from the
// trainer's own tables: byte for byte serialize_policy of policy_from_trainer (with `tuned`),
// without the copy of the tables (65 MB for the default layout) that needs.
std::string serialize_trainer_policy(const Trainer& trainer, const std::optional<TunedLevels>& tuned);

std::string serialize_policy(const Policy& policy);
Policy parse_policy(const std::string& bytes, const std::string& source_name);
void save_policy(const Policy& policy, const std::filesystem::path& file);
Policy load_policy(const std::filesystem::path& file);

}  // namespace sfgm
