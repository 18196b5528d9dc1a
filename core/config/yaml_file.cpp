#include "core/config/yaml_file.hpp"

#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace mvp {
namespace {

// OpenCV's FileStorage writes "%YAML:1.0"; YAML 1.x wants "%YAML 1.0", and yaml-cpp refuses version 1.0
// directives anyway. The directive carries nothing we need, so it is blanked (keeping line numbers).
std::string dropOpenCvDirective(std::string text) {
  if (text.rfind("%YAML", 0) == 0) {
    const std::size_t end = text.find('\n');
    text.replace(0, end == std::string::npos ? text.size() : end, "");
  }
  return text;
}

}  // namespace

YAML::Node parseYamlString(const std::string& text, const std::string& source_name) {
  try {
    return YAML::Load(dropOpenCvDirective(text));
  } catch (const YAML::Exception& e) {
    throw Error(source_name, e.mark.is_null() ? "" : lineLocation(e.mark.line + 1), e.msg);
  }
}

YAML::Node loadYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path, "", "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseYamlString(buffer.str(), path);
}

}  // namespace mvp
