#include "app/python/vector_env.hpp"

#include <stdexcept>

namespace sfgm::py {

std::size_t element_bytes(ObsType t) { return t == ObsType::float32 ? 4 : 8; }

VectorEpisodes::VectorEpisodes(const std::vector<Scenario>& scenarios, int n, std::uint64_t seed, int threads,
                               LrfMethod lrf, std::optional<int> max_steps, bool record)
    : seed_(seed), episode_count_(static_cast<std::size_t>(std::max(n, 0)), 0), pool_(threads) {
  if (scenarios.empty()) throw std::invalid_argument("VectorEnv needs at least one scenario");
  if (n < 1) throw std::invalid_argument("VectorEnv needs n >= 1 episodes");
  episodes_.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    episodes_.emplace_back(scenarios[static_cast<std::size_t>(i) % scenarios.size()], lrf, max_steps, record);
  for (const GuideEpisode& e : episodes_)
    if (e.beam_count() != episodes_.front().beam_count())
      throw std::invalid_argument("VectorEnv: scenario \"" + e.scenario().name + "\" has " +
                                  std::to_string(e.beam_count()) + " LRF beams, \"" +
                                  episodes_.front().scenario().name + "\" " +
                                  std::to_string(episodes_.front().beam_count()) + ": one batch needs one shape");
  fields_ = observation_fields(episodes_.front().beam_count(), episodes_.front().max_range_m());
  for (const ObsField& f : fields_) row_bytes_.push_back(element_bytes(f.type) * static_cast<std::size_t>(f.length));
}

ObsBuffers VectorEpisodes::row(const ObsBuffers& b, std::size_t i) const {
  ObsBuffers r;
  for (std::size_t f = 0; f < b.fields.size(); ++f)
    r.fields.push_back(static_cast<char*>(b.fields[f]) + i * row_bytes_[f]);
  return r;
}

void VectorEpisodes::reset(std::optional<std::uint64_t> seed, const ObsBuffers& obs) {
  if (seed) seed_ = *seed;
  pool_.run(episodes_.size(), [&](std::size_t i) {
    episode_count_[i] = 0;
    episodes_[i].reset(seed_ + i);
    episode_count_[i] = 1;
    fill_observation(episodes_[i].episode().observation(), row(obs, i));
  });
}

void VectorEpisodes::step(const int* levels, const BatchBuffers& out) {
  const std::size_t n = episodes_.size();
  pool_.run(n, [&](std::size_t i) {
    GuideEpisode& e = episodes_[i];
    if (!e.started()) throw std::logic_error("VectorEnv.step() before reset()");
    ParameterLevels l{};
    for (std::size_t k = 0; k < kParameterCount; ++k) l[k] = levels[i * kParameterCount + k];
    const Frame& frame = e.step(l);
    out.reward[i] = frame.reward.total();
    const StepEnd end = e.end();
    out.terminated[i] = end.terminated;
    out.truncated[i] = end.truncated;
    out.status[i] = static_cast<std::int32_t>(e.episode().status());
    out.ended[i] = end.terminated || end.truncated;
    out.final_hash[i] = 0;
    out.final_seed[i] = 0;
    if (out.ended[i]) {
      fill_observation(e.episode().observation(), row(out.final_obs, i));
      out.final_hash[i] = e.hash().value_or(0);
      out.final_seed[i] = e.seed();
      e.reset(seed_ + i + episode_count_[i] * n);
      ++episode_count_[i];
    }
    fill_observation(e.episode().observation(), row(out.obs, i));
  });
}

}  // namespace sfgm::py
