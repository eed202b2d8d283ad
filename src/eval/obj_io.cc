// OBJ reading: vertices (with optional colours) and faces; the rest is ignored.
#include <fstream>
#include <sstream>

#include "benthic/core/error.h"
#include "benthic/eval/model.h"

namespace benthic {
namespace {

// The vertex index of one "a/b/c" face corner, 0-based; negative OBJ indices count back.
int CornerIndex(const std::string& corner, std::size_t vertex_count, const std::string& where) {
  const std::string first = corner.substr(0, corner.find('/'));
  int index = 0;
  try {
    std::size_t used = 0;
    index = std::stoi(first, &used);
    if (used != first.size()) throw std::invalid_argument(first);
  } catch (const std::exception&) {
    throw BadInput(where + ": bad face corner '" + corner + "'");
  }
  if (index < 0) index += static_cast<int>(vertex_count) + 1;
  if (index < 1 || index > static_cast<int>(vertex_count)) {
    throw BadInput(where + ": face index " + first + " refers to no vertex read so far");
  }
  return index - 1;
}

}  // namespace

Model ReadObj(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw BadInput(path + ": cannot be read (missing or not readable)");
  Model model;
  model.path = path;
  std::string line;
  std::size_t number = 0;
  bool some_coloured = false, some_plain = false;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = path + " line " + std::to_string(number);
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "v") {
      std::vector<double> v;
      double x;
      while (words >> x) v.push_back(x);
      if (v.size() != 3 && v.size() != 6) {
        throw BadInput(where + ": a vertex needs 3 coordinates (and optionally r g b)");
      }
      model.vertices.emplace_back(v[0], v[1], v[2]);
      (v.size() == 6 ? some_coloured : some_plain) = true;
      if (v.size() == 6) model.colours.emplace_back(v[3], v[4], v[5]);
    } else if (key == "f") {
      std::vector<int> polygon;
      std::string corner;
      while (words >> corner) polygon.push_back(CornerIndex(corner, model.vertices.size(), where));
      if (polygon.size() < 3) throw BadInput(where + ": a face needs at least 3 vertices");
      for (std::size_t j = 1; j + 1 < polygon.size(); ++j) {
        model.faces.emplace_back(polygon[0], polygon[j], polygon[j + 1]);
      }
    }
  }
  if (some_coloured && some_plain) model.colours.clear();  // colour only when every vertex has one
  return model;
}

}  // namespace benthic
