#pragma once
// The COCO-panoptic category ids the simulator writes into label images (the vocabulary of the
// panoptic segmenter the paper uses). COCO has no column class: a segmenter calls columns
// building-other, so that is what columns are labelled. 0 marks masked pixels (void). A ray that leaves
// the building (through a window) is labelled window-other.
#include <cstdint>

#include "sim/site_model.hpp"

namespace mvp::sim::coco {

constexpr std::uint8_t kVoid = 0;
constexpr std::uint8_t kCardboard = 100;      // material stacks, boxes
constexpr std::uint8_t kLight = 130;          // strip lights
constexpr std::uint8_t kWindow = 181;         // window-other: the outside seen through facade openings
constexpr std::uint8_t kFence = 185;          // fence-merged: props, scaffolds, pipes (thin frames)
constexpr std::uint8_t kCeiling = 186;        // ceiling-merged
constexpr std::uint8_t kFloor = 190;          // floor-other-merged
constexpr std::uint8_t kBuildingOther = 197;  // building-other-merged: columns
constexpr std::uint8_t kWall = 199;           // wall-other-merged

inline std::uint8_t labelOf(Surface surface) {
  switch (surface) {
    case Surface::Wall: return kWall;
    case Surface::Floor: return kFloor;
    case Surface::Ceiling: return kCeiling;
    case Surface::Column: return kBuildingOther;
    case Surface::Clutter: return kCardboard;
    case Surface::Prop:
    case Surface::Scaffold:
    case Surface::Pipe: return kFence;
    case Surface::Lamp: return kLight;
  }
  return kVoid;
}

}  // namespace mvp::sim::coco
