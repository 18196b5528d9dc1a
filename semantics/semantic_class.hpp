#pragma once
// The classes the wall module cares about, and the table that maps a segmenter's label values to them.
// The default table is COCO-panoptic's category ids (the vocabulary of the panoptic segmenter the paper
// uses, and what the simulator writes into its label images).
#include <cstdint>
#include <string>
#include <unordered_map>

#include "core/config/config.hpp"

namespace mvp {

enum class SemanticClass : std::uint8_t { Unknown, Wall, Floor, Ceiling, Column, Other };

const char* toString(SemanticClass c);

class ClassTable {
 public:
  // COCO panoptic: wall-brick 171, wall-stone 175, wall-tile 176, wall-wood 177, wall-other-merged 199;
  // floor-wood 118, floor-other-merged 190; ceiling-merged 186; building-other-merged 197 (a segmenter's
  // name for columns, COCO having no column class). 0 is void (masked); every other value is Other.
  static ClassTable cocoPanoptic();
  // {wall: [ids], floor: [ids], ceiling: [ids], column: [ids], void: [ids]}: the listed values, every other
  // value Other. Error on a value listed twice or outside 0-65535.
  static ClassTable fromConfig(const ConfigNode& node);

  SemanticClass classOf(int label) const;

 private:
  void assign(int label, SemanticClass c, const ConfigNode* node, const std::string& key);
  std::unordered_map<int, SemanticClass> classes_;
};

}  // namespace mvp
