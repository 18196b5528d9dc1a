#pragma once
// Reads a YAML file into a yaml-cpp node, turning every failure into mvp::Error with the file and line.
// Accepts OpenCV's "%YAML:1.0" first line (Kalibr/Hilti/EuRoC files), which yaml-cpp rejects as written.
#include <string>
#include <yaml-cpp/yaml.h>

namespace mvp {

YAML::Node loadYamlFile(const std::string& path);
YAML::Node parseYamlString(const std::string& text, const std::string& source_name);

}  // namespace mvp
