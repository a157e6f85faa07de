// The random engine every stochastic operator takes explicitly. xoshiro256** seeded through
// SplitMix64: fast, small, and the same stream on every platform and compiler, which the
// standard library's distributions do not promise. So a run is a function of its seed alone,
// whichever thread runs it.
#pragma once

#include <cstdint>
#include <limits>

namespace acoga {

namespace detail {
__extension__ typedef unsigned __int128 uint128;  // GCC and Clang; the multiply-shift needs it
}

class Rng {
 public:
  using result_type = std::uint64_t;

  explicit Rng(std::uint64_t seed = 0) noexcept {
    std::uint64_t x = seed;
    for (auto& s : s_) s = splitmix64(x);
  }

  static constexpr result_type min() noexcept { return 0; }
  static constexpr result_type max() noexcept { return std::numeric_limits<result_type>::max(); }

  result_type operator()() noexcept {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in [0, 1), 53 random bits.
  double uniform() noexcept { return double((*this)() >> 11) * 0x1.0p-53; }

  // Uniform integer in [0, n), n > 0, without modulo bias (Lemire's multiply-shift method).
  std::uint64_t below(std::uint64_t n) noexcept {
    detail::uint128 m = static_cast<detail::uint128>((*this)()) * n;
    auto low = static_cast<std::uint64_t>(m);
    if (low < n) {
      const std::uint64_t threshold = (0 - n) % n;
      while (low < threshold) {
        m = static_cast<detail::uint128>((*this)()) * n;
        low = static_cast<std::uint64_t>(m);
      }
    }
    return static_cast<std::uint64_t>(m >> 64);
  }

  bool chance(double p) noexcept { return uniform() < p; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) noexcept { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix64(std::uint64_t& x) noexcept {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t s_[4];
};

// The seed of stream k of a run seeded `seed`: stream 0 is the seed itself, each other a
// SplitMix64 mix of the two, so that streams of nearby seeds and indices do not overlap. A
// planning session's replan k draws from stream k (session.hpp).
inline std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t k) noexcept {
  if (k == 0) return seed;
  std::uint64_t z = seed + k * 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform numbers in [0, 1) of 32 random bits, two from each draw of the engine: half its cost,
// for the ants' rule, whose choices need no finer steps. below() draws from the engine itself.
class PairedUniform {
 public:
  explicit PairedUniform(Rng& rng) noexcept : rng_(&rng) {}
  double uniform() noexcept {
    if (have_spare_) {
      have_spare_ = false;
      return double(spare_) * 0x1.0p-32;
    }
    const std::uint64_t x = (*rng_)();
    spare_ = static_cast<std::uint32_t>(x);
    have_spare_ = true;
    return double(x >> 32) * 0x1.0p-32;
  }
  std::uint64_t below(std::uint64_t n) noexcept { return rng_->below(n); }

 private:
  Rng* rng_;
  std::uint32_t spare_ = 0;
  bool have_spare_ = false;
};

}  // namespace acoga
