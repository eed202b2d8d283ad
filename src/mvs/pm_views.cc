#include "pm_views.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace benthic::pm {
namespace {

Eigen::Matrix3d Intrinsics(const Pinhole& c) {
  Eigen::Matrix3d k;
  k << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1;
  return k;
}

}  // namespace

SourceTerms MakeSourceTerms(const LevelView& reference, const LevelView& source,
                            const Rigid3d& src_from_ref) {
  const Eigen::Matrix3d k_ref = Intrinsics(reference.camera), k_src = Intrinsics(source.camera);
  const Eigen::Matrix3d rotation = src_from_ref.rotation.toRotationMatrix();
  SourceTerms terms;
  terms.image = &source.image;
  terms.camera = source.camera;
  terms.a = (k_src * rotation * k_ref.inverse()).cast<float>();
  terms.b = (k_src * src_from_ref.translation).cast<float>();
  const Rigid3d ref_from_src = src_from_ref.Inverse();
  terms.ref_from_src_rotation = ref_from_src.rotation.toRotationMatrix().cast<float>();
  terms.ref_from_src_translation = ref_from_src.translation.cast<float>();
  return terms;
}

BilinearTable MakeBilinearTable(const GreyImage& image) {
  BilinearTable table;
  table.width = image.width;
  table.height = image.height;
  table.coefficients.resize(4 * image.pixels.size());
  const int w = image.width, h = image.height;
  for (int y = 0; y < h; ++y) {
    const int y1 = std::min(y + 1, h - 1);
    for (int x = 0; x < w; ++x) {
      const int x1 = std::min(x + 1, w - 1);
      const float p00 = image.pixels[static_cast<std::size_t>(y) * w + x];
      const float p10 = image.pixels[static_cast<std::size_t>(y) * w + x1];
      const float p01 = image.pixels[static_cast<std::size_t>(y1) * w + x];
      const float p11 = image.pixels[static_cast<std::size_t>(y1) * w + x1];
      float* c = &table.coefficients[4 * (static_cast<std::size_t>(y) * w + x)];
      c[0] = p00;
      c[1] = p10 - p00;
      c[2] = p01 - p00;
      c[3] = p00 - p10 - p01 + p11;
    }
  }
  return table;
}

}  // namespace benthic::pm
