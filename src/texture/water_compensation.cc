#include "benthic/texture/water_compensation.h"

#include <cmath>

#include <spdlog/fmt/fmt.h>

namespace benthic {
namespace {

constexpr double kMinLighting = 0.05;  // of a light at the camera facing the point

}  // namespace

double LightTerm(const LightPaths& lights, double attenuation, double range) {
  double sum = 0;
  for (int l = 0; l < lights.count; ++l) {
    sum += lights.irradiance[l] * std::exp(-attenuation * (range + lights.distance[l]));
  }
  return std::max(sum, kMinLighting / (range * range) * std::exp(-2 * attenuation * range));
}

int FalloffTermCount(int degree) { return degree * (degree + 3) / 2; }

std::vector<double> FalloffTerms(int degree, double u, double v) {
  std::vector<double> terms;
  terms.reserve(FalloffTermCount(degree));
  for (int total = 1; total <= degree; ++total) {
    for (int i = total; i >= 0; --i) {
      terms.push_back(std::pow(u, i) * std::pow(v, total - i));
    }
  }
  return terms;
}

Eigen::Vector2d Falloff::Normalised(const Eigen::Vector2d& pixel) const {
  return {2 * pixel.x() / width - 1, 2 * pixel.y() / height - 1};
}

double Falloff::Gain(const Eigen::Vector2d& pixel) const {
  if (coefficients.empty()) return std::exp(log_gain);
  const Eigen::Vector2d uv = Normalised(pixel);
  const std::vector<double> terms = FalloffTerms(degree, uv.x(), uv.y());
  double sum = log_gain;
  for (std::size_t k = 0; k < terms.size(); ++k) sum += coefficients[k] * terms[k];
  return std::exp(sum);
}

Eigen::Vector3f WaterCompensation::Restore(const Eigen::Vector3f& linear,
                                           const TexelGeometry& t) const {
  if (mode == "none") return linear;
  const double d = t.range;
  const double vignetting = std::pow(t.cos_axis, 4);
  const double falloff = t.falloff ? t.falloff->Gain(t.pixel) : 1.0;
  Eigen::Vector3f out;
  for (int c = 0; c < 3; ++c) {
    const double veil = vignetting * veiling[c] * (1 - std::exp(-attenuation[c] * d));
    out[c] = static_cast<float>(scale * (linear[c] - veil) /
                                (vignetting * falloff * LightTerm(t.lights, attenuation[c], d)));
  }
  return out;
}

std::string WaterCompensation::Describe() const {
  if (mode == "none") return "none";
  return fmt::format("{}: attenuation (R, G, B) = ({:.4f}, {:.4f}, {:.4f}) /m, veiling light = "
                     "({:.4f}, {:.4f}, {:.4f})", mode, attenuation[0], attenuation[1],
                     attenuation[2], veiling[0], veiling[1], veiling[2]);
}

}  // namespace benthic
