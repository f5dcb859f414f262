#pragma once
// TrialResults as bytes, bit for bit (every double as its 8 bytes), so that trials run by a
// Dask worker in another process or on another machine reach the report writer exactly as
// evaluate() would have returned them. Same-architecture little-endian machines only.
#include <string>
#include <vector>

#include "core/learn/evaluation.hpp"

namespace sfgm::py {

std::string encode_trials(const std::vector<TrialResult>& trials);
// Throws std::invalid_argument on bytes that are not encode_trials' output.
std::vector<TrialResult> decode_trials(const std::string& bytes);

}  // namespace sfgm::py
