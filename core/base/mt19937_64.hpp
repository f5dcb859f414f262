#pragma once
// The episode's random engine: std::mt19937_64's exact sequence - the same seeding from one
// value and the same outputs, so every std distribution draws the same numbers from it - with
// a branch-free refresh of the state. libstdc++'s refresh picks the twist matrix with a branch
// on a random bit of each word, mispredicted half the time; at ~760 draws per noisy scan that
// made drawing the range noise's uniforms about twice as slow (tests/core/test_mt19937_64.cpp
// checks the sequence against std::mt19937_64).
#include <array>
#include <cstdint>

namespace sfgm {

class Mt19937_64 {
 public:
  using result_type = std::uint64_t;
  static constexpr result_type default_seed = 5489u;

  explicit Mt19937_64(result_type value = default_seed) { seed(value); }
  void seed(result_type value) {
    state_[0] = value;
    for (std::size_t i = 1; i < kN; ++i) state_[i] = kInitMultiplier * (state_[i - 1] ^ (state_[i - 1] >> 62)) + i;
    index_ = kN;
  }
  static constexpr result_type min() { return 0; }
  static constexpr result_type max() { return ~result_type{0}; }

  result_type operator()() {
    if (index_ >= kN) refresh();
    return temper(state_[index_++]);
  }
  // Block access for a caller that draws many values in a row (the scan's range noise): the
  // untempered words of the next draws, at least one (the state is refreshed when used up);
  // temper(word i) is what the i-th next call of operator() returns. skip(n) then consumes
  // the first n <= count of them, as n calls would.
  struct Words {
    const result_type* data;
    std::size_t count;
  };
  Words pending() {
    if (index_ >= kN) refresh();
    return {state_.data() + index_, kN - index_};
  }
  void skip(std::size_t n) { index_ += n; }
  static constexpr result_type temper(result_type z) {  // as std::mt19937_64
    z ^= (z >> 29) & 0x5555555555555555ULL;
    z ^= (z << 17) & 0x71d67fffeda60000ULL;
    z ^= (z << 37) & 0xfff7eee000000000ULL;
    return z ^ (z >> 43);
  }
  void discard(unsigned long long count) {
    for (; count > 0; --count) (*this)();
  }
  bool operator==(const Mt19937_64& other) const { return index_ == other.index_ && state_ == other.state_; }
  bool operator!=(const Mt19937_64& other) const { return !(*this == other); }

 private:
  static constexpr std::size_t kN = 312, kM = 156;
  static constexpr result_type kInitMultiplier = 6364136223846793005ULL;

  static result_type twist(result_type upper_from, result_type lower_from, result_type with) {
    const result_type y = (upper_from & 0xffffffff80000000ULL) | (lower_from & 0x7fffffffULL);
    return with ^ (y >> 1) ^ ((result_type{0} - (y & 1)) & 0xb5026f5aa96619e9ULL);  // no branch on y's low bit
  }
  void refresh() {
    for (std::size_t k = 0; k < kN - kM; ++k) state_[k] = twist(state_[k], state_[k + 1], state_[k + kM]);
    for (std::size_t k = kN - kM; k < kN - 1; ++k) state_[k] = twist(state_[k], state_[k + 1], state_[k + kM - kN]);
    state_[kN - 1] = twist(state_[kN - 1], state_[0], state_[kM - 1]);
    index_ = 0;
  }

  std::array<result_type, kN> state_{};
  std::size_t index_ = kN;
};

}  // namespace sfgm
