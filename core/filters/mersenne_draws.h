#pragma once
/// The filter's draws from the chain's std::mt19937_64, the same numbers rng() gives, with the
/// engine's state block refilled without branches.
///
/// Why: GCC 12 compiles libstdc++'s refill (mersenne_twister_engine::_M_gen_rand) with a
/// branch on the low bit of every new word, which mispredicts half the time; in the particle
/// filter, which draws about two numbers per particle-step, that refill took 15% of the time
/// (perf, N = 100). MersenneDraws refills the same 312 words by the same recurrence with the
/// branch replaced by a mask, then tempers as operator() does, so the engine and every
/// distribution driven through it see exactly the numbers, and the engine exactly the state,
/// they would have seen without it (tests/core/filters/mersenne_draws_test.cpp).
///
/// The engine's state is private; mersenne_draws.cpp reaches it once, at start-up, by the
/// explicit-instantiation rule ([temp.spec]: access checking does not apply to the names in an
/// explicit instantiation), with libstdc++'s member names, so this is for libstdc++ only: with
/// any other library MersenneDraws simply calls rng().

#include <cstddef>
#include <cstdint>

#include "rollout/random.h"

namespace bps {

#if defined(__GLIBCXX__)
namespace mersenne_detail {

inline constexpr std::size_t kWords = 312;  // mt19937_64's n
/// Rng::_M_x (the 312 words) and Rng::_M_p (the next word's index), set by
/// mersenne_draws.cpp before main() runs.
extern std::uint_fast64_t (Rng::*words)[kWords];
extern std::size_t Rng::*index;

}  // namespace mersenne_detail
#endif

/// A uniform random bit generator over `rng` (it must outlive this); use it where `rng`
/// would be used, e.g. boost::random::normal_distribution<double>()(draws).
class MersenneDraws {
 public:
  using result_type = Rng::result_type;
#if defined(__GLIBCXX__)
  explicit MersenneDraws(Rng& rng)
      : rng_(rng), words_(rng.*mersenne_detail::words), index_(rng.*mersenne_detail::index) {}
#else
  explicit MersenneDraws(Rng& rng) : rng_(rng) {}
#endif
  static constexpr result_type min() { return Rng::min(); }
  static constexpr result_type max() { return Rng::max(); }

  result_type operator()() {
#if defined(__GLIBCXX__)
    if (index_ >= kWords) [[unlikely]] {
      Refill(words_);
      index_ = 0;
    }
    // operator()'s tempering, with mt19937_64's constants.
    result_type z = words_[index_++];
    z ^= (z >> 29) & 0x5555555555555555ULL;
    z ^= (z << 17) & 0x71d67fffeda60000ULL;
    z ^= (z << 37) & 0xfff7eee000000000ULL;
    z ^= (z >> 43);
    return z;
#else
    return rng_();
#endif
  }

 private:
  static constexpr std::size_t kWords = 312;  // mt19937_64's n
  static constexpr std::size_t kShift = 156;  // m

  // _M_gen_rand's recurrence; (y & 1) ? a : 0 as the mask -(y & 1) & a.
  static void Refill(std::uint_fast64_t* x) {
    constexpr std::uint_fast64_t kUpper = ~std::uint_fast64_t{0} << 31;
    constexpr std::uint_fast64_t kLower = ~kUpper;
    constexpr std::uint_fast64_t kA = 0xb5026f5aa96619e9ULL;
    auto twist = [](std::uint_fast64_t far, std::uint_fast64_t y) {
      return far ^ (y >> 1) ^ ((std::uint_fast64_t{0} - (y & 1)) & kA);
    };
    for (std::size_t k = 0; k < kWords - kShift; ++k) {
      x[k] = twist(x[k + kShift], (x[k] & kUpper) | (x[k + 1] & kLower));
    }
    for (std::size_t k = kWords - kShift; k < kWords - 1; ++k) {
      x[k] = twist(x[k + kShift - kWords], (x[k] & kUpper) | (x[k + 1] & kLower));
    }
    x[kWords - 1] = twist(x[kShift - 1], (x[kWords - 1] & kUpper) | (x[0] & kLower));
  }

  Rng& rng_;
#if defined(__GLIBCXX__)
  std::uint_fast64_t* words_;
  std::size_t& index_;
#endif
};

}  // namespace bps
