// The feature tables of the database: keypoints, descriptors, matches, two_view_geometries,
// with COLMAP's blob layouts (see database.h).
#include <algorithm>
#include <cmath>

#include "benthic/core/database.h"
#include "benthic/core/error.h"
#include "sqlite_statement.h"

namespace benthic {
using internal::Statement;
namespace {

// uint32 rows x 2 in COLMAP's order; `swap` when the caller's first image is the larger id.
std::vector<std::uint32_t> MatchBlob(const FeatureMatches& matches, bool swap) {
  std::vector<std::uint32_t> data;
  data.reserve(matches.size() * 2);
  for (const auto& [ia, ib] : matches) {
    data.push_back(swap ? ib : ia);
    data.push_back(swap ? ia : ib);
  }
  return data;
}

// Columns 0, 1, 2 of `s` are rows, cols, data.
FeatureMatches MatchesFromBlob(const Statement& s, const std::string& what, bool swap) {
  const auto data = s.Blob<std::uint32_t>(2);
  const std::int64_t rows = s.Int(0);
  Ensure((rows == 0 || s.Int(1) == 2) && data.size() == static_cast<std::size_t>(rows) * 2,
         what + " blob has a bad size");
  FeatureMatches out;
  out.reserve(data.size() / 2);
  for (std::size_t i = 0; i + 1 < data.size(); i += 2) {
    out.emplace_back(swap ? data[i + 1] : data[i], swap ? data[i] : data[i + 1]);
  }
  return out;
}

std::array<double, 9> Transposed(const std::array<double, 9>& m) {
  return {m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]};
}

// The inverse of a 3x3 matrix; all zeros (COLMAP's "no homography") stays zero.
std::array<double, 9> Inverted(const std::array<double, 9>& m) {
  const double c0 = m[4] * m[8] - m[5] * m[7];
  const double c1 = m[5] * m[6] - m[3] * m[8];
  const double c2 = m[3] * m[7] - m[4] * m[6];
  const double det = m[0] * c0 + m[1] * c1 + m[2] * c2;
  if (det == 0 || !std::isfinite(det)) return {};
  const double s = 1 / det;
  return {c0 * s, (m[2] * m[7] - m[1] * m[8]) * s, (m[1] * m[5] - m[2] * m[4]) * s,
          c1 * s, (m[0] * m[8] - m[2] * m[6]) * s, (m[2] * m[3] - m[0] * m[5]) * s,
          c2 * s, (m[1] * m[6] - m[0] * m[7]) * s, (m[0] * m[4] - m[1] * m[3]) * s};
}

// b_from_a -> a_from_b: q* and -R(q)^T t.
void InvertPose(std::array<double, 4>& q, std::array<double, 3>& t) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double R[9] = {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
                       2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                       2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
  const std::array<double, 3> u = t;
  for (int i = 0; i < 3; ++i) t[i] = -(R[i] * u[0] + R[3 + i] * u[1] + R[6 + i] * u[2]);
  q = {w, -x, -y, -z};
}

}  // namespace

void Database::WriteKeypoints(ImageId image_id, const Keypoints& k) {
  Ensure(k.data.size() == static_cast<std::size_t>(k.rows) * k.cols, "keypoints: bad shape");
  Statement s(handle_,
              "INSERT OR REPLACE INTO keypoints(image_id, rows, cols, data) VALUES(?, ?, ?, ?)",
              path_);
  s.Bind(1, image_id.value).Bind(2, std::int64_t{k.rows}).Bind(3, std::int64_t{k.cols});
  s.BindBlob(4, k.data.data(), k.data.size() * sizeof(float)).Run();
}

std::optional<Keypoints> Database::ReadKeypoints(ImageId image_id) const {
  Statement s(handle_, "SELECT rows, cols, data FROM keypoints WHERE image_id = ?", path_);
  s.Bind(1, image_id.value);
  if (!s.Step()) return std::nullopt;
  Keypoints k;
  k.rows = static_cast<int>(s.Int(0));
  k.cols = static_cast<int>(s.Int(1));
  k.data = s.Blob<float>(2);
  Ensure(k.data.size() == static_cast<std::size_t>(k.rows) * k.cols,
         path_ + ": keypoints of image " + std::to_string(image_id.value) + " have a bad size");
  return k;
}

void Database::WriteDescriptors(ImageId image_id, const Descriptors& d) {
  Ensure(d.data.size() == static_cast<std::size_t>(d.rows) * d.cols, "descriptors: bad shape");
  Statement s(handle_,
              "INSERT OR REPLACE INTO descriptors(image_id, rows, cols, data) VALUES(?, ?, ?, ?)",
              path_);
  s.Bind(1, image_id.value).Bind(2, std::int64_t{d.rows}).Bind(3, std::int64_t{d.cols});
  s.BindBlob(4, d.data.data(), d.data.size()).Run();
}

std::optional<Descriptors> Database::ReadDescriptors(ImageId image_id) const {
  Statement s(handle_, "SELECT rows, cols, data FROM descriptors WHERE image_id = ?", path_);
  s.Bind(1, image_id.value);
  if (!s.Step()) return std::nullopt;
  Descriptors d;
  d.rows = static_cast<int>(s.Int(0));
  d.cols = static_cast<int>(s.Int(1));
  d.data = s.Blob<std::uint8_t>(2);
  Ensure(d.data.size() == static_cast<std::size_t>(d.rows) * d.cols,
         path_ + ": descriptors of image " + std::to_string(image_id.value) + " have a bad size");
  return d;
}

void Database::WriteMatches(ImageId a, ImageId b, const FeatureMatches& matches) {
  const std::vector<std::uint32_t> data = MatchBlob(matches, b < a);
  Statement s(handle_,
              "INSERT OR REPLACE INTO matches(pair_id, rows, cols, data) VALUES(?, ?, 2, ?)",
              path_);
  s.Bind(1, PairIdFromImageIds(a, b)).Bind(2, static_cast<std::int64_t>(matches.size()));
  s.BindBlob(3, data.data(), data.size() * sizeof(std::uint32_t)).Run();
}

FeatureMatches Database::ReadMatches(ImageId a, ImageId b) const {
  Statement s(handle_, "SELECT rows, cols, data FROM matches WHERE pair_id = ?", path_);
  s.Bind(1, PairIdFromImageIds(a, b));
  if (!s.Step()) return {};
  return MatchesFromBlob(s, path_ + ": matches", b < a);
}

void Database::WriteTwoViewGeometry(ImageId a, ImageId b, const TwoViewGeometryRow& g) {
  const bool swap = b < a;
  const std::vector<std::uint32_t> data = MatchBlob(g.inliers, swap);
  const std::array<double, 9> F = swap ? Transposed(g.F) : g.F;
  const std::array<double, 9> E = swap ? Transposed(g.E) : g.E;
  const std::array<double, 9> H = swap ? Inverted(g.H) : g.H;
  std::array<double, 4> q = g.qvec;
  std::array<double, 3> t = g.tvec;
  if (swap) InvertPose(q, t);
  Statement s(handle_,
              "INSERT OR REPLACE INTO two_view_geometries(pair_id, rows, cols, data, config, F, E, "
              "H, qvec, tvec) VALUES(?, ?, 2, ?, ?, ?, ?, ?, ?, ?)",
              path_);
  s.Bind(1, PairIdFromImageIds(a, b)).Bind(2, static_cast<std::int64_t>(g.inliers.size()));
  s.BindBlob(3, data.data(), data.size() * sizeof(std::uint32_t));
  s.Bind(4, static_cast<std::int64_t>(g.config));
  s.BindBlob(5, F.data(), sizeof(F)).BindBlob(6, E.data(), sizeof(E)).BindBlob(7, H.data(), sizeof(H));
  s.BindBlob(8, q.data(), sizeof(q)).BindBlob(9, t.data(), sizeof(t)).Run();
}

std::optional<TwoViewGeometryRow> Database::ReadTwoViewGeometry(ImageId a, ImageId b) const {
  Statement s(handle_,
              "SELECT rows, cols, data, config, F, E, H, qvec, tvec FROM two_view_geometries "
              "WHERE pair_id = ?",
              path_);
  s.Bind(1, PairIdFromImageIds(a, b));
  if (!s.Step()) return std::nullopt;
  const bool swap = b < a;
  TwoViewGeometryRow g;
  g.inliers = MatchesFromBlob(s, path_ + ": two_view_geometries", swap);
  g.config = static_cast<TwoViewConfig>(s.Int(3));
  const std::string what = path_ + ": two_view_geometries of pair " +
                           std::to_string(PairIdFromImageIds(a, b));
  // COLMAP writes empty matrices for pairs it could not verify.
  const auto read = [&](int col, auto& out) {
    const auto values = s.Blob<double>(col);
    if (values.empty()) return;
    Ensure(values.size() == out.size(), what + " has a matrix of the wrong size");
    std::copy(values.begin(), values.end(), out.begin());
  };
  read(4, g.F);
  read(5, g.E);
  read(6, g.H);
  read(7, g.qvec);
  read(8, g.tvec);
  if (swap) {
    g.F = Transposed(g.F);
    g.E = Transposed(g.E);
    g.H = Inverted(g.H);
    InvertPose(g.qvec, g.tvec);
  }
  return g;
}

std::vector<ImageId> Database::ReadKeypointImageIds() const {
  Statement s(handle_, "SELECT image_id FROM keypoints ORDER BY image_id", path_);
  std::vector<ImageId> out;
  while (s.Step()) out.emplace_back(s.Int(0));
  return out;
}

std::vector<std::pair<ImageId, int>> Database::ReadKeypointCounts() const {
  Statement s(handle_, "SELECT image_id, rows FROM keypoints ORDER BY image_id", path_);
  std::vector<std::pair<ImageId, int>> out;
  while (s.Step()) out.emplace_back(ImageId(s.Int(0)), static_cast<int>(s.Int(1)));
  return out;
}

std::vector<std::int64_t> Database::ReadTwoViewGeometryPairIds() const {
  Statement s(handle_, "SELECT pair_id FROM two_view_geometries ORDER BY pair_id", path_);
  std::vector<std::int64_t> out;
  while (s.Step()) out.push_back(s.Int(0));
  return out;
}

void Database::ClearMatches() { Execute("DELETE FROM matches; DELETE FROM two_view_geometries"); }

void Database::ClearFeatures() {
  Execute("DELETE FROM keypoints; DELETE FROM descriptors");
  ClearMatches();
}

}  // namespace benthic
