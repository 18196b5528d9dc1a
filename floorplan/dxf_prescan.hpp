#pragma once
// A structural check of DXF text before dxflib sees it. dxflib accepts truncated files and skips entity
// types it does not know without a word; this pass turns those cases into mvp::Error with the line, and
// reads $INSUNITS and each entity's (type, layer).
#include <set>
#include <string>
#include <vector>

namespace mvp {

struct DxfEntityRef {
  std::string type;   // LINE, LWPOLYLINE, ...
  std::string layer;  // "0" when the entity names none
  std::size_t line = 0;
  bool in_block = false;
};

struct DxfPrescan {
  int insunits = -1;                  // -1 when the header has no $INSUNITS
  std::vector<DxfEntityRef> entities;  // of the ENTITIES and BLOCKS sections
  std::set<std::string> layers;        // every layer an entity uses
};

// Entity types a floor-plan loader can meet; anything else is reported as unknown.
bool isKnownDxfEntityType(const std::string& type);

// Throws Error(source, "line N", ...) on: odd line count / missing EOF (truncation), a group code that is
// not an integer, an unknown entity type, a missing ENTITIES section.
DxfPrescan prescanDxf(const std::string& text, const std::string& source);

}  // namespace mvp
