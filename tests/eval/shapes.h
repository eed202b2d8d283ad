#pragma once
// Test surfaces with known geometry for the eval tests.
#include <cmath>
#include <map>
#include <random>

#include "benthic/eval/model.h"
#include "benthic/eval/similarity.h"

namespace benthic::testing {

// An n x n grid on the unit square (size metres a side), z = height(x, y), normals up.
template <typename Height>
Model MakeGrid(int n, double size, Height height) {
  Model m;
  m.path = "grid";
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = size * i / n, y = size * j / n;
      m.vertices.emplace_back(x, y, height(x, y));
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.faces.emplace_back(a, b, d);
      m.faces.emplace_back(a, d, c);
    }
  }
  return m;
}

// A rugged terrain of smooth bumps: no symmetry, so ICP has one answer.
inline Model MakeTerrain(int n = 120, double size = 1.0) {
  return MakeGrid(n, size, [](double x, double y) {
    return 0.08 * std::sin(5.1 * x + 0.3) * std::cos(3.7 * y - 0.2) + 0.05 * std::sin(9 * x * y) +
           0.03 * std::exp(-20 * ((x - 0.3) * (x - 0.3) + (y - 0.7) * (y - 0.7)));
  });
}

// A subdivided icosahedron with every vertex exactly on the sphere of `radius`.
inline Model MakeSphere(double radius, int subdivisions) {
  Model m;
  m.path = "sphere";
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> v = {{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0},
                                    {0, -1, t}, {0, 1, t},  {0, -1, -t}, {0, 1, -t},
                                    {t, 0, -1}, {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p.normalize();
  std::vector<Eigen::Vector3i> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> middle;
    const auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return middle[key] = static_cast<int>(v.size()) - 1;
    };
    std::vector<Eigen::Vector3i> finer;
    for (const auto& tri : f) {
      const int ab = mid(tri[0], tri[1]), bc = mid(tri[1], tri[2]), ca = mid(tri[2], tri[0]);
      finer.insert(finer.end(), {{tri[0], ab, ca}, {tri[1], bc, ab}, {tri[2], ca, bc}, {ab, bc, ca}});
    }
    f = finer;
  }
  for (auto& p : v) m.vertices.push_back(radius * p);
  m.faces = f;
  return m;
}

inline Model Moved(const Model& m, const Sim3d& s) {
  Model out = m;
  for (auto& v : out.vertices) v = s * v;
  return out;
}

inline Sim3d MakeSim(double scale, const Eigen::Vector3d& axis, double degrees,
                     const Eigen::Vector3d& translation) {
  Sim3d s;
  s.scale = scale;
  s.rotation = Eigen::AngleAxisd(degrees * M_PI / 180, axis.normalized()).toRotationMatrix();
  s.translation = translation;
  return s;
}

}  // namespace benthic::testing
