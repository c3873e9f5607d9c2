#pragma once
// Private to the sensors: the keys that seed each random draw, so a draw depends on
// what it is for (robot, purpose, item, time) and not on the order of calls.

#include <bit>
#include <cstdint>

namespace cohort::sim::sensors_detail {

// What a draw is for; part of its key.
enum class DrawPurpose : std::uint64_t { localization = 1, obstacle = 2, wall = 3, teammate = 4, object = 5, drop = 6,
                                       sensed_teammate = 7 };

// SplitMix64's output function (Steele, Lea and Flood): a bijection that spreads
// every input bit over the whole word.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Folds `value` into the key `key`.
constexpr std::uint64_t combine(std::uint64_t key, std::uint64_t value) { return mix64(key ^ mix64(value)); }

// A robot's own stream: SplitMix64 of seed ^ id.
constexpr std::uint64_t robot_key(std::uint64_t seed, std::int32_t id) {
  return mix64(seed ^ static_cast<std::uint64_t>(static_cast<std::uint32_t>(id)));
}

// A moment of the world: its tick and the bits of its time.
inline std::uint64_t time_key(std::uint64_t tick, double time_s) {
  return combine(mix64(tick), std::bit_cast<std::uint64_t>(time_s));
}

// The key of one draw.
constexpr std::uint64_t draw_key(std::uint64_t robot, DrawPurpose purpose, std::uint64_t item, std::uint64_t when) {
  return combine(combine(combine(robot, static_cast<std::uint64_t>(purpose)), item), when);
}

}  // namespace cohort::sim::sensors_detail
