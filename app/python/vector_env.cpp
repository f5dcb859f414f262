#include "app/python/vector_env.hpp"

#include <stdexcept>

namespace sfgm::py {
namespace {

std::vector<ObsBuffers> rows_of(std::vector<std::vector<unsigned char>>& fields,
                                const std::vector<std::size_t>& row_bytes, std::size_t n) {
  std::vector<ObsBuffers> rows(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t f = 0; f < fields.size(); ++f) rows[i].fields.push_back(fields[f].data() + i * row_bytes[f]);
  return rows;
}

}  // namespace

std::size_t element_bytes(ObsType t) { return t == ObsType::float32 ? 4 : 8; }

VectorEpisodes::VectorEpisodes(const std::vector<Scenario>& scenarios, int n, std::uint64_t seed, int threads,
                               LrfMethod lrf, std::optional<int> max_steps, bool record)
    : seed_(seed), pool_(threads) {
  if (scenarios.empty()) throw std::invalid_argument("VectorEnv needs at least one scenario");
  if (n < 1) throw std::invalid_argument("VectorEnv needs n >= 1 episodes");
  const auto rows = static_cast<std::size_t>(n);
  episodes_.reserve(rows);
  for (std::size_t i = 0; i < rows; ++i)
    episodes_.emplace_back(scenarios[i % scenarios.size()], lrf, max_steps, record);
  for (const GuideEpisode& e : episodes_)
    if (e.beam_count() != episodes_.front().beam_count())
      throw std::invalid_argument("VectorEnv: scenario \"" + e.scenario().name + "\" has " +
                                  std::to_string(e.beam_count()) + " LRF beams, \"" +
                                  episodes_.front().scenario().name + "\" " +
                                  std::to_string(episodes_.front().beam_count()) + ": one batch needs one shape");
  fields_ = observation_fields(episodes_.front().beam_count(), episodes_.front().max_range_m());
  for (const ObsField& f : fields_) {
    row_bytes_.push_back(element_bytes(f.type) * static_cast<std::size_t>(f.length));
    results_.obs.emplace_back(rows * row_bytes_.back());
    results_.final_obs.emplace_back(rows * row_bytes_.back());
  }
  obs_rows_ = rows_of(results_.obs, row_bytes_, rows);
  final_rows_ = rows_of(results_.final_obs, row_bytes_, rows);
  episode_count_.assign(rows, 0);
  levels_.assign(rows * kParameterCount, 0);
  results_.reward.assign(rows, 0.0);
  results_.terminated.assign(rows, 0);
  results_.truncated.assign(rows, 0);
  results_.ended.assign(rows, 0);
  results_.status.assign(rows, 0);
  results_.final_hash.assign(rows, 0);
  results_.final_seed.assign(rows, 0);
  step_item_ = [this](std::size_t i) { step_one(i); };
}

void VectorEpisodes::reset(std::optional<std::uint64_t> seed) {
  if (seed) seed_ = *seed;
  pool_.run(episodes_.size(), [&](std::size_t i) {
    episode_count_[i] = 0;
    episodes_[i].reset(seed_ + i);
    episode_count_[i] = 1;
    fill_observation(episodes_[i].episode().observation(), obs_rows_[i]);
  });
}

void VectorEpisodes::start_step(const int* levels) {
  for (const GuideEpisode& e : episodes_)
    if (!e.started()) throw std::logic_error("VectorEnv.step() before reset()");
  std::copy(levels, levels + levels_.size(), levels_.begin());
  pool_.start(episodes_.size(), step_item_);
}

void VectorEpisodes::finish_step() { pool_.finish(); }

void VectorEpisodes::step_one(std::size_t i) {
  GuideEpisode& e = episodes_[i];
  ParameterLevels l{};
  for (std::size_t k = 0; k < kParameterCount; ++k) l[k] = levels_[i * kParameterCount + k];
  const Frame& frame = e.step(l);
  BatchResults& out = results_;
  out.reward[i] = frame.reward.total();
  const StepEnd end = e.end();
  out.terminated[i] = end.terminated;
  out.truncated[i] = end.truncated;
  out.status[i] = static_cast<std::int32_t>(e.episode().status());
  out.ended[i] = end.terminated || end.truncated;
  out.final_hash[i] = 0;
  out.final_seed[i] = 0;
  if (out.ended[i]) {
    fill_observation(e.episode().observation(), final_rows_[i]);
    out.final_hash[i] = e.hash().value_or(0);
    out.final_seed[i] = e.seed();
    e.reset(seed_ + i + episode_count_[i] * episodes_.size());
    ++episode_count_[i];
  }
  fill_observation(e.episode().observation(), obs_rows_[i]);
}

}  // namespace sfgm::py
