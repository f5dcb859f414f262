#include "core/io/policy_io.hpp"

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/io/atomic_file.hpp"
#include "core/io/json_reader.hpp"
#include "core/io/policy_header.hpp"

namespace sfgm {
namespace {

using nlohmann::json;

constexpr const char* kMagic = "SFGM-POLICY";

[[noreturn]] void fail(const std::string& source, const std::string& what) { throw FileError(source, what); }

template <typename T>
void put(std::string& out, const T& v) {
  char buf[sizeof(T)];
  std::memcpy(buf, &v, sizeof(T));
  out.append(buf, sizeof(T));
}

template <typename T>
T take(const char*& p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  p += sizeof(T);
  return v;
}

std::size_t record_bytes(int tables) {
  return 2 * sizeof(std::uint32_t) +
         static_cast<std::size_t>(tables) * kActionCount * (sizeof(float) + sizeof(std::uint8_t));
}

// The file: the header line, the JSON header, the visited states' records.
std::string serialize(policy_detail::PolicyHeader header, const QTables& t) {
  const std::vector<std::uint32_t> visited = t.visited_states();
  header.visited_states = visited.size();
  header.tables = t.table_count();
  const json header_json = policy_detail::header_to_json(header);

  std::string payload;
  payload.reserve(visited.size() * record_bytes(t.table_count()));
  for (std::uint32_t x : visited) {
    put(payload, x);
    put(payload, t.visits(x));
    for (int k = 0; k < t.table_count(); ++k)
      for (int a = 0; a < kActionCount; ++a) put(payload, t.q(k, x, a));
    for (int k = 0; k < t.table_count(); ++k)
      for (int a = 0; a < kActionCount; ++a) put(payload, t.update_count(k, x, a));
  }
  const std::string head = header_json.dump(1) + "\n";
  std::uint64_t sum = fnv1a64(head.data(), head.size());
  sum = fnv1a64(payload.data(), payload.size(), sum);
  std::ostringstream first;
  first << kMagic << ' ' << kPolicyVersion << ' ' << head.size() << ' ' << payload.size() << ' ' << hex64(sum) << '\n';
  return first.str() + head + payload;
}

}  // namespace

std::string serialize_trainer_policy(const Trainer& trainer, const std::optional<TunedLevels>& tuned) {
  policy_detail::PolicyHeader header;
  header.config = trainer.config();
  header.seed = trainer.seed();
  header.scenarios = scenario_refs(trainer.scenarios());
  header.history = trainer.history();
  header.tuned_baseline = tuned;
  return serialize(std::move(header), trainer.learner().tables());
}

std::string serialize_policy(const Policy& policy) {
  policy_detail::PolicyHeader header;
  header.config = policy.config;
  header.seed = policy.seed;
  header.scenarios = policy.scenarios;
  header.history = policy.history;
  header.tuned_baseline = policy.tuned_baseline;
  return serialize(std::move(header), policy.learner.tables());
}

Policy parse_policy(const std::string& bytes, const std::string& source) {
  const std::size_t eol = bytes.find('\n');
  if (eol == std::string::npos || eol > 200) fail(source, "not an SFGM policy file (no header line)");
  std::istringstream first(bytes.substr(0, eol));
  std::string magic, sum_hex;
  long long version = 0, head_size = -1, payload_size = -1;
  first >> magic >> version >> head_size >> payload_size >> sum_hex;
  if (magic != kMagic)
    fail(source, "not an SFGM policy file (starts with '" + bytes.substr(0, std::min<std::size_t>(eol, 20)) + "')");
  if (version != kPolicyVersion)
    fail(source, "policy format version " + std::to_string(version) + ", this build reads version " +
                     std::to_string(kPolicyVersion));
  if (!first || head_size < 0 || payload_size < 0 || sum_hex.size() != 16) fail(source, "malformed header line");
  // Each size alone must fit the file, so their sum below cannot wrap.
  if (static_cast<unsigned long long>(head_size) > bytes.size() ||
      static_cast<unsigned long long>(payload_size) > bytes.size())
    fail(source, "truncated: " + std::to_string(bytes.size()) + " bytes, the header line announces more");
  const std::size_t expected = eol + 1 + static_cast<std::size_t>(head_size) + static_cast<std::size_t>(payload_size);
  if (bytes.size() < expected)
    fail(source,
         "truncated: " + std::to_string(bytes.size()) + " bytes, the header announces " + std::to_string(expected));
  if (bytes.size() > expected)
    fail(source, "corrupt: " + std::to_string(bytes.size() - expected) + " unexpected bytes after the payload");
  const char* head_begin = bytes.data() + eol + 1;
  const char* payload_begin = head_begin + head_size;
  std::uint64_t sum = fnv1a64(head_begin, static_cast<std::size_t>(head_size));
  sum = fnv1a64(payload_begin, static_cast<std::size_t>(payload_size), sum);
  if (hex64(sum) != sum_hex) {
    std::uint64_t legacy = fnv1a64(head_begin, static_cast<std::size_t>(head_size), kLegacyFnv1aOffset);
    legacy = fnv1a64(payload_begin, static_cast<std::size_t>(payload_size), legacy);
    if (hex64(legacy) == sum_hex)
      fail(source,
           "written by an earlier build whose checksum and scenario fingerprints used a wrong FNV-1a offset "
           "basis; retrain it with this build");
  }
  if (hex64(sum) != sum_hex)
    fail(source, "corrupt: checksum mismatch (file says " + sum_hex + ", content gives " + hex64(sum) + ")");

  policy_detail::PolicyHeader header =
      policy_detail::read_policy_header(std::string(head_begin, payload_begin), source, 2);
  Policy p{header.config,
           header.seed,
           std::move(header.scenarios),
           std::move(header.history),
           header.tuned_baseline,
           QLearner(header.config.q)};
  QTables& t = p.learner.tables();
  if (header.tables != t.table_count())
    fail(source, "table count " + std::to_string(header.tables) + " does not fit layout " +
                     std::string(layout_name(header.config.q.layout)));
  // visited_states <= the state count (checked with the header), so the product cannot wrap.
  const std::size_t states = header.visited_states;
  if (states * record_bytes(t.table_count()) != static_cast<std::size_t>(payload_size))
    fail(source,
         "payload of " + std::to_string(payload_size) + " bytes does not hold " + std::to_string(states) + " states");
  const char* cursor = payload_begin;
  long long previous = -1;
  for (std::size_t i = 0; i < states; ++i) {
    const auto x = take<std::uint32_t>(cursor);
    const auto visits = take<std::uint32_t>(cursor);
    if (x >= t.state_count() || static_cast<long long>(x) <= previous || visits == 0)
      fail(source, "corrupt payload: bad state record " + std::to_string(i));
    previous = x;
    t.set_visits(x, visits);
    for (int k = 0; k < t.table_count(); ++k)
      for (int a = 0; a < kActionCount; ++a) {
        const float q = take<float>(cursor);
        // A checksum proves the bytes, not the values: a NaN would spread through every update.
        if (!std::isfinite(q))
          fail(source, "corrupt payload: Q value of state " + std::to_string(x) + ", table " + std::to_string(k) +
                           ", action " + std::to_string(a) + " is not finite");
        t.set_q(k, x, a, q);
      }
    for (int k = 0; k < t.table_count(); ++k)
      for (int a = 0; a < kActionCount; ++a) t.set_update_count(k, x, a, take<std::uint8_t>(cursor));
  }
  return p;
}

void save_policy(const Policy& policy, const std::filesystem::path& file) {
  write_file_atomically(file, serialize_policy(policy));
}

Policy load_policy(const std::filesystem::path& file) {
  // The largest policy (every state visited, joint layout) is ~70 MB.
  constexpr std::size_t kMaxPolicyBytes = std::size_t{256} << 20;
  return parse_policy(read_text_file(file.string(), kMaxPolicyBytes), file.string());
}

}  // namespace sfgm
