#include "semantics/semantic_class.hpp"

namespace mvp {

const char* toString(SemanticClass c) {
  switch (c) {
    case SemanticClass::Unknown: return "unknown";
    case SemanticClass::Wall: return "wall";
    case SemanticClass::Floor: return "floor";
    case SemanticClass::Ceiling: return "ceiling";
    case SemanticClass::Column: return "column";
    case SemanticClass::Other: return "other";
  }
  return "unknown";
}

ClassTable ClassTable::cocoPanoptic() {
  ClassTable table;
  for (int id : {171, 175, 176, 177, 199}) table.classes_[id] = SemanticClass::Wall;
  for (int id : {118, 190}) table.classes_[id] = SemanticClass::Floor;
  table.classes_[186] = SemanticClass::Ceiling;
  table.classes_[197] = SemanticClass::Column;
  table.classes_[0] = SemanticClass::Unknown;
  return table;
}

void ClassTable::assign(int label, SemanticClass c, const ConfigNode* node, const std::string& key) {
  if (label < 0 || label > 65535) node->fail(key, "label " + std::to_string(label) + " is outside 0-65535");
  if (!classes_.emplace(label, c).second) node->fail(key, "label " + std::to_string(label) + " is listed twice");
}

ClassTable ClassTable::fromConfig(const ConfigNode& node) {
  ClassTable table;
  const std::pair<const char*, SemanticClass> keys[] = {{"wall", SemanticClass::Wall},
                                                        {"floor", SemanticClass::Floor},
                                                        {"ceiling", SemanticClass::Ceiling},
                                                        {"column", SemanticClass::Column},
                                                        {"void", SemanticClass::Unknown}};
  for (const auto& [key, c] : keys) {
    for (int label : node.get<std::vector<int>>(key, {})) table.assign(label, c, &node, key);
  }
  return table;
}

SemanticClass ClassTable::classOf(int label) const {
  const auto it = classes_.find(label);
  return it == classes_.end() ? SemanticClass::Other : it->second;
}

}  // namespace mvp
