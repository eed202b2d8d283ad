// Wavefront OBJ and MTL reading and writing (obj.h).
#include "benthic/geometry/obj.h"

#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "benthic/core/atomic_file.h"
#include "benthic/core/error.h"

#include <spdlog/spdlog.h>

namespace fs = std::filesystem;

namespace benthic {
namespace {

// An OBJ index (1-based, or negative counting back from `count`) as 0-based; BadInput when it
// names nothing read so far.
int ObjIndex(const std::string& text, std::size_t count, const std::string& where,
             const char* what) {
  int index = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), index);
  if (error != std::errc() || end != text.data() + text.size()) {
    throw BadInput(where + ": bad face corner index '" + text + "'");
  }
  if (index < 0) index += static_cast<int>(count) + 1;
  if (index < 1 || index > static_cast<int>(count)) {
    throw BadInput(where + ": face index " + text + " refers to no " + what + " read so far");
  }
  return index - 1;
}

struct Corner {
  int vertex = 0;
  int uv = -1;  // -1: none
};

Corner ParseCorner(const std::string& corner, std::size_t vertices, std::size_t uvs,
                   const std::string& where) {
  const std::size_t slash = corner.find('/');
  Corner c;
  c.vertex = ObjIndex(corner.substr(0, slash), vertices, where, "vertex");
  if (slash == std::string::npos) return c;
  const std::size_t second = corner.find('/', slash + 1);
  const std::string uv = corner.substr(slash + 1, second == std::string::npos ? std::string::npos : second - slash - 1);
  // A texture coordinate that is not there leaves the corner without one (the mesh is then
  // read untextured) rather than failing: the geometry is still good.
  if (!uv.empty()) {
    try {
      c.uv = ObjIndex(uv, uvs, where, "texture coordinate");
    } catch (const BadInput&) {
      c.uv = -1;
    }
  }
  return c;
}

// The materials of an MTL file; none, with a warning, when it cannot be read (a mesh whose
// material file was lost is still a mesh).
std::map<std::string, Material> ReadMtl(const std::string& path, const std::string& where) {
  std::ifstream in(path);
  if (!in) {
    spdlog::warn("{}: its material file {} cannot be read; the materials have no textures", where,
                 path);
    return {};
  }
  std::map<std::string, Material> materials;
  std::string line, current;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // written on Windows
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "newmtl") {
      words >> current;
      materials[current].name = current;
    } else if (key == "map_Kd" && !current.empty()) {
      std::getline(words >> std::ws, materials[current].diffuse_map);
    } else if (key == "Kd" && !current.empty()) {
      Eigen::Vector3f kd;
      if (words >> kd[0] >> kd[1] >> kd[2]) materials[current].diffuse = kd;
    }
  }
  return materials;
}

class ObjReader {
 public:
  explicit ObjReader(std::string path) : path_(std::move(path)) {}

  TriangleMesh Read() {
    std::ifstream in(path_);
    if (!in) throw BadInput(path_ + ": cannot be read (missing or not readable)");
    std::string line;
    while (std::getline(in, line)) {
      ++number_;
      Line(line);
    }
    if (coloured_ && plain_) mesh_.colours.clear();  // colour only when every vertex has one
    if (!every_face_has_uv_ || !mesh_.HasUvs()) mesh_.uvs.clear();
    FinishMaterials();
    CheckTriangleMesh(mesh_, path_);
    return std::move(mesh_);
  }

 private:
  std::string Where() const { return path_ + " line " + std::to_string(number_); }

  // One line, without its comment ('#' to the end) and a Windows line end.
  void Line(std::string line) {
    line = line.substr(0, line.find('#'));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "v") Vertex(words);
    else if (key == "vt") TexCoord(words);
    else if (key == "f") Face(words);
    else if (key == "mtllib") Library(words);
    else if (key == "usemtl") UseMaterial(words);
  }

  void Vertex(std::istringstream& words) {
    std::vector<double> v;
    std::string word;
    while (words >> word) {
      double x = 0;
      const char* begin = word.data() + (word.size() > 1 && word[0] == '+' ? 1 : 0);
      const auto [end, error] = std::from_chars(begin, word.data() + word.size(), x);
      if (error != std::errc() || end != word.data() + word.size()) {
        throw BadInput(Where() + ": a vertex coordinate is not a number: '" + word + "'");
      }
      v.push_back(x);
    }
    if (v.size() != 3 && v.size() != 6) {
      throw BadInput(Where() + ": a vertex needs 3 coordinates (and optionally r g b)");
    }
    mesh_.vertices.emplace_back(v[0], v[1], v[2]);
    (v.size() == 6 ? coloured_ : plain_) = true;
    if (v.size() == 6) mesh_.colours.emplace_back(v[3], v[4], v[5]);
  }

  // `vt u [v [w]]`: v is 0 when missing, w is not used.
  void TexCoord(std::istringstream& words) {
    float u = 0, v = 0;
    if (!(words >> u)) throw BadInput(Where() + ": a texture coordinate needs at least u");
    if (!(words >> v)) v = 0;
    uvs_.emplace_back(u, v);
  }

  void Face(std::istringstream& words) {
    std::vector<Corner> polygon;
    std::string corner;
    while (words >> corner) {
      polygon.push_back(ParseCorner(corner, mesh_.vertices.size(), uvs_.size(), Where()));
    }
    if (polygon.size() < 3) throw BadInput(Where() + ": a face needs at least 3 vertices");
    for (std::size_t j = 1; j + 1 < polygon.size(); ++j) {
      mesh_.faces.emplace_back(polygon[0].vertex, polygon[j].vertex, polygon[j + 1].vertex);
      mesh_.face_materials.push_back(material_);
      for (const std::size_t k : {std::size_t{0}, j, j + 1}) {
        if (polygon[k].uv < 0) every_face_has_uv_ = false;
        else mesh_.uvs.push_back(uvs_[polygon[k].uv]);
      }
    }
  }

  void Library(std::istringstream& words) {
    std::string name;
    std::getline(words >> std::ws, name);
    const fs::path mtl = fs::path(path_).parent_path() / name;
    for (auto& [key, material] : ReadMtl(mtl.string(), Where())) library_[key] = material;
  }

  // A material named in no MTL file read so far has no texture.
  void UseMaterial(std::istringstream& words) {
    std::string name;
    words >> name;
    for (std::size_t i = 0; i < mesh_.materials.size(); ++i) {
      if (mesh_.materials[i].name == name) {
        material_ = static_cast<int>(i);
        return;
      }
    }
    material_ = static_cast<int>(mesh_.materials.size());
    const auto it = library_.find(name);
    mesh_.materials.push_back(it != library_.end() ? it->second : Material{name, ""});
  }

  // Faces before any usemtl get a material of their own when others have one.
  void FinishMaterials() {
    if (mesh_.materials.empty()) {
      mesh_.face_materials.clear();
      return;
    }
    const int none = static_cast<int>(mesh_.materials.size());
    bool used = false;
    for (int& m : mesh_.face_materials) {
      if (m < 0) m = none, used = true;
    }
    if (used) mesh_.materials.push_back({"none", ""});
  }

  std::string path_;
  std::size_t number_ = 0;
  TriangleMesh mesh_;
  std::vector<Eigen::Vector2f> uvs_;
  std::map<std::string, Material> library_;
  int material_ = -1;  // none yet
  bool coloured_ = false, plain_ = false, every_face_has_uv_ = true;
};

void AppendReal(std::string& out, double value) {
  char buffer[32];
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, value,
                                   std::chars_format::general, 17).ptr);
}

std::string MtlText(const TriangleMesh& mesh) {
  std::string out = "# benthic materials\n";
  for (const Material& m : mesh.materials) {
    out += "newmtl " + m.name + "\nKa 1 1 1\nKd " + std::to_string(m.diffuse[0]) + " " +
           std::to_string(m.diffuse[1]) + " " + std::to_string(m.diffuse[2]) + "\nKs 0 0 0\nillum 1\n";
    if (!m.diffuse_map.empty()) out += "map_Kd " + m.diffuse_map + "\n";
  }
  return out;
}

std::string ObjText(const TriangleMesh& mesh, const std::string& mtl_name) {
  std::string out = "# benthic mesh: " + std::to_string(mesh.vertices.size()) + " vertices, " +
                    std::to_string(mesh.faces.size()) + " triangles\n";
  if (!mesh.materials.empty()) out += "mtllib " + mtl_name + "\n";
  for (const Eigen::Vector3d& v : mesh.vertices) {
    out += 'v';
    for (int k = 0; k < 3; ++k) AppendReal(out += ' ', v[k]);
    out += '\n';
  }
  for (const Eigen::Vector3f& n : mesh.normals) {
    out += "vn";
    for (int k = 0; k < 3; ++k) AppendReal(out += ' ', n[k]);
    out += '\n';
  }
  for (const Eigen::Vector2f& t : mesh.uvs) {
    AppendReal(out += "vt ", t.x());
    AppendReal(out += ' ', t.y());
    out += '\n';
  }
  const bool uv = mesh.HasUvs(), normals = mesh.HasNormals();
  int material = -1;
  for (std::size_t i = 0; i < mesh.faces.size(); ++i) {
    const int m = mesh.face_materials.empty() ? 0 : mesh.face_materials[i];
    if (!mesh.materials.empty() && m != material) out += "usemtl " + mesh.materials[material = m].name + "\n";
    out += 'f';
    for (int k = 0; k < 3; ++k) {
      const std::string v = std::to_string(mesh.faces[i][k] + 1);
      out += ' ' + v;
      if (uv) out += '/' + std::to_string(3 * i + k + 1);
      if (normals) out += (uv ? "/" : "//") + v;
    }
    out += '\n';
  }
  return out;
}

}  // namespace

TriangleMesh ReadObj(const std::string& path) { return ObjReader(path).Read(); }

void WriteObj(const std::string& path, const TriangleMesh& mesh) {
  Ensure(mesh.normals.empty() || mesh.HasNormals(), "mesh: normals do not match the vertices");
  Ensure(mesh.uvs.empty() || mesh.HasUvs(), "mesh: texture coordinates do not match the faces");
  Ensure(mesh.face_materials.empty() || mesh.face_materials.size() == mesh.faces.size(),
         "mesh: face materials do not match the faces");
  for (const int m : mesh.face_materials) {
    Ensure(m >= 0 && m < static_cast<int>(std::max<std::size_t>(mesh.materials.size(), 1)),
           "mesh: a face's material does not exist");
  }
  const fs::path mtl = fs::path(path).replace_extension(".mtl");
  if (!mesh.materials.empty()) WriteFileAtomic(mtl.string(), MtlText(mesh));
  WriteFileAtomic(path, ObjText(mesh, mtl.filename().string()));
}

}  // namespace benthic
