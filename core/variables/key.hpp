#pragma once
// Typed variable keys: a symbol naming what the variable is and an index, X(3) is the pose of keyframe 3.
// Symbols keep unrelated id spaces apart, so no variable id is ever made by adding offsets.
#include <compare>
#include <cstdint>
#include <functional>
#include <string>

namespace mvp {

class Key {
 public:
  constexpr Key() = default;
  constexpr Key(char symbol, std::uint64_t index) : symbol_(symbol), index_(index) {}

  // Parses "X12" (symbol letter + decimal index); throws mvp::Error otherwise.
  static Key parse(const std::string& text);

  constexpr char symbol() const { return symbol_; }
  constexpr std::uint64_t index() const { return index_; }
  std::string str() const;

  constexpr auto operator<=>(const Key&) const = default;

 private:
  char symbol_ = '?';
  std::uint64_t index_ = 0;
};

// The symbols in use. Plan faces (F) are fixed plan walls, W the walls detected in the map.
constexpr Key X(std::uint64_t i) { return Key('X', i); }  // body (IMU) pose, world_T_body
constexpr Key V(std::uint64_t i) { return Key('V', i); }  // body velocity, world frame
constexpr Key B(std::uint64_t i) { return Key('B', i); }  // IMU bias [gyro; accel]
constexpr Key L(std::uint64_t j) { return Key('L', j); }  // 3D map point, world frame
constexpr Key W(std::uint64_t k) { return Key('W', k); }  // detected wall plane
constexpr Key F(std::uint64_t k) { return Key('F', k); }  // floor-plan face plane (normally fixed)
constexpr Key G(std::uint64_t k) { return Key('G', k); }  // gravity direction (inertial initialization)
constexpr Key S(std::uint64_t k) { return Key('S', k); }  // map scale (inertial initialization)

}  // namespace mvp

template <>
struct std::hash<mvp::Key> {
  std::size_t operator()(const mvp::Key& key) const noexcept {
    return std::hash<std::uint64_t>()((static_cast<std::uint64_t>(key.symbol()) << 56) ^ key.index());
  }
};
