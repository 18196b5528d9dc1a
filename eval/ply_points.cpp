#include "eval/ply_points.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.hpp"

namespace mvp::eval {
namespace {

enum class Format { kAscii, kLittleEndian, kBigEndian };

struct Property {
  std::string name;
  std::string type;
  std::size_t size = 0;
  bool is_list = false;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

std::size_t scalarSize(const std::string& type) {
  static const std::map<std::string, std::size_t> sizes{
      {"char", 1},  {"uchar", 1},  {"int8", 1},   {"uint8", 1},   {"short", 2},   {"ushort", 2},
      {"int16", 2}, {"uint16", 2}, {"int", 4},    {"uint", 4},    {"int32", 4},   {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

template <typename T>
T readRaw(const char* bytes, bool swap) {
  char buffer[sizeof(T)];
  std::memcpy(buffer, bytes, sizeof(T));
  if (swap) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(buffer[i], buffer[sizeof(T) - 1 - i]);
  }
  T value;
  std::memcpy(&value, buffer, sizeof(T));
  return value;
}

double decodeScalar(const std::string& type, const char* bytes, bool swap) {
  if (type == "char" || type == "int8") return readRaw<std::int8_t>(bytes, swap);
  if (type == "uchar" || type == "uint8") return readRaw<std::uint8_t>(bytes, swap);
  if (type == "short" || type == "int16") return readRaw<std::int16_t>(bytes, swap);
  if (type == "ushort" || type == "uint16") return readRaw<std::uint16_t>(bytes, swap);
  if (type == "int" || type == "int32") return readRaw<std::int32_t>(bytes, swap);
  if (type == "uint" || type == "uint32") return readRaw<std::uint32_t>(bytes, swap);
  if (type == "float" || type == "float32") return readRaw<float>(bytes, swap);
  return readRaw<double>(bytes, swap);
}

struct Header {
  Format format = Format::kAscii;
  std::vector<Element> elements;
};

Header readHeader(std::istream& in, const std::string& path, std::size_t* line_number) {
  std::string line;
  if (!std::getline(in, line) || line.substr(0, 3) != "ply") throw Error(path, "line 1", "not a PLY file");
  *line_number = 1;
  Header header;
  bool has_format = false;
  while (std::getline(in, line)) {
    ++*line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "end_header") {
      if (!has_format) throw Error(path, lineLocation(*line_number), "the header has no format line");
      return header;
    }
    if (keyword == "format") {
      std::string format;
      words >> format;
      if (format == "ascii") header.format = Format::kAscii;
      else if (format == "binary_little_endian") header.format = Format::kLittleEndian;
      else if (format == "binary_big_endian") header.format = Format::kBigEndian;
      else throw Error(path, lineLocation(*line_number), "unknown format '" + format + "'");
      has_format = true;
    } else if (keyword == "element") {
      Element element;
      long long count = -1;
      words >> element.name >> count;
      if (!words || count < 0) throw Error(path, lineLocation(*line_number), "malformed element line");
      element.count = static_cast<std::size_t>(count);
      header.elements.push_back(element);
    } else if (keyword == "property") {
      if (header.elements.empty()) throw Error(path, lineLocation(*line_number), "property before any element");
      Property property;
      words >> property.type;
      if (property.type == "list") {
        std::string count_type, item_type;
        words >> count_type >> item_type >> property.name;
        property.is_list = true;
      } else {
        words >> property.name;
        property.size = scalarSize(property.type);
        if (property.size == 0) throw Error(path, lineLocation(*line_number), "unknown type '" + property.type + "'");
      }
      header.elements.back().properties.push_back(property);
    } else if (keyword != "comment" && keyword != "obj_info" && !keyword.empty()) {
      throw Error(path, lineLocation(*line_number), "unknown header line '" + line + "'");
    }
  }
  throw Error(path, "", "the header has no end_header line");
}

int propertyIndex(const Element& element, const std::string& name) {
  for (std::size_t i = 0; i < element.properties.size(); ++i) {
    if (element.properties[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

std::vector<Eigen::Vector3d> readPlyPoints(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "", "cannot open file");
  std::size_t line_number = 0;
  const Header header = readHeader(in, path, &line_number);

  std::vector<Eigen::Vector3d> points;
  for (const Element& element : header.elements) {
    const bool is_vertex = element.name == "vertex";
    int axes[3] = {-1, -1, -1};
    if (is_vertex) {
      axes[0] = propertyIndex(element, "x");
      axes[1] = propertyIndex(element, "y");
      axes[2] = propertyIndex(element, "z");
      if (axes[0] < 0 || axes[1] < 0 || axes[2] < 0) throw Error(path, "header", "vertex element lacks x, y or z");
    }
    // Elements after the vertices are never reached; before them, a binary list has no fixed row size.
    for (const Property& property : element.properties) {
      if (property.is_list && (is_vertex || header.format != Format::kAscii)) {
        throw Error(path, "header", "list property '" + property.name + "' in element '" + element.name +
                                        "' is not supported (only after the vertices)");
      }
    }
    if (header.format == Format::kAscii) {
      std::string line;
      for (std::size_t row = 0; row < element.count; ++row) {
        if (!std::getline(in, line)) throw Error(path, lineLocation(line_number + 1), "file ends before the data does");
        ++line_number;
        if (!is_vertex) continue;
        std::istringstream values(line);
        std::vector<double> fields(element.properties.size());
        for (double& field : fields) values >> field;
        if (!values) throw Error(path, lineLocation(line_number), "expected " + std::to_string(fields.size()) + " numbers");
        points.emplace_back(fields[axes[0]], fields[axes[1]], fields[axes[2]]);
      }
    } else {
      const bool swap = (header.format == Format::kBigEndian) != (std::endian::native == std::endian::big);
      std::size_t row_size = 0;
      std::vector<std::size_t> offsets;
      for (const Property& property : element.properties) {
        offsets.push_back(row_size);
        row_size += property.size;
      }
      std::vector<char> row(row_size);
      for (std::size_t r = 0; r < element.count; ++r) {
        if (!in.read(row.data(), static_cast<std::streamsize>(row_size))) {
          throw Error(path, "element " + element.name + " row " + std::to_string(r), "file ends before the data does");
        }
        if (!is_vertex) continue;
        Eigen::Vector3d p;
        for (int axis = 0; axis < 3; ++axis) {
          const Property& property = element.properties[axes[axis]];
          p(axis) = decodeScalar(property.type, row.data() + offsets[axes[axis]], swap);
        }
        points.push_back(p);
      }
    }
    if (is_vertex) return points;
  }
  throw Error(path, "header", "no vertex element");
}

}  // namespace mvp::eval
