#include "benthic/synth/noise.h"

#include <algorithm>
#include <cmath>

namespace benthic {
namespace {

double Fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }

// Dot product of a pseudo-random unit gradient at lattice (ix, iy) with the offset (dx, dy):
// one of 16 directions evenly around the circle, chosen by a cheap lattice hash.
double Gradient(std::uint64_t seed, std::int64_t ix, std::int64_t iy, double dx, double dy) {
  static const double kCos[16] = {1.0, 0.9238795325, 0.7071067812, 0.3826834324,
                                  0.0, -0.3826834324, -0.7071067812, -0.9238795325,
                                  -1.0, -0.9238795325, -0.7071067812, -0.3826834324,
                                  0.0, 0.3826834324, 0.7071067812, 0.9238795325};
  const std::uint64_t h = HashMix(seed ^ (static_cast<std::uint64_t>(ix) * 0x9e3779b97f4a7c15ull) ^
                              (static_cast<std::uint64_t>(iy) * 0xc2b2ae3d27d4eb4full));
  const unsigned k = static_cast<unsigned>(h >> 60);
  return kCos[k] * dx + kCos[(k + 12) & 15] * dy;  // (cos a, sin a) with sin a = cos(a - 90°)
}

}  // namespace

double HashToGaussian(std::uint64_t h1, std::uint64_t h2) {
  const double u1 = 1.0 - HashToUnit(h1);  // (0, 1]
  const double u2 = HashToUnit(h2);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

double GradientNoise2(std::uint64_t seed, double x, double y) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
  const double dx = x - fx, dy = y - fy;
  const double u = Fade(dx), v = Fade(dy);
  const double n00 = Gradient(seed, ix, iy, dx, dy);
  const double n10 = Gradient(seed, ix + 1, iy, dx - 1, dy);
  const double n01 = Gradient(seed, ix, iy + 1, dx, dy - 1);
  const double n11 = Gradient(seed, ix + 1, iy + 1, dx - 1, dy - 1);
  const double nx0 = n00 + u * (n10 - n00), nx1 = n01 + u * (n11 - n01);
  return 1.4142135623730951 * (nx0 + v * (nx1 - nx0));
}

double Fbm2(std::uint64_t seed, double x, double y, double base_wavelength, int octaves,
            double lacunarity, double gain) {
  double sum = 0, norm = 0, amplitude = 1, frequency = 1.0 / base_wavelength;
  for (int o = 0; o < octaves; ++o) {
    // Each octave is shifted and rotated a little so that lattice lines do not align.
    const double c = 0.8, s = 0.6;
    const double rx = c * x - s * y, ry = s * x + c * y;
    sum += amplitude * GradientNoise2(seed + 1013 * o, rx * frequency + 17.3 * o,
                                      ry * frequency - 9.1 * o);
    norm += amplitude;
    amplitude *= gain;
    frequency *= lacunarity;
    x = rx;
    y = ry;
  }
  return sum / norm;
}

double Speckles(std::uint64_t seed, double x, double y, double density, double radius) {
  // Cells of about one dot each; each cell holds a dot at a random place and size.
  const double cell = 1.0 / std::sqrt(density);
  const auto cx = static_cast<std::int64_t>(std::floor(x / cell));
  const auto cy = static_cast<std::int64_t>(std::floor(y / cell));
  double coverage = 0;
  for (std::int64_t j = cy - 1; j <= cy + 1; ++j) {
    for (std::int64_t i = cx - 1; i <= cx + 1; ++i) {
      const std::uint64_t h = HashInts(seed, i, j);
      const double px = (i + HashToUnit(h)) * cell;
      const double py = (j + HashToUnit(HashMix(h))) * cell;
      const double r = radius * (0.3 + 0.7 * HashToUnit(HashMix(h + 1)));
      const double d2 = (x - px) * (x - px) + (y - py) * (y - py);
      if (d2 >= 1.21 * r * r) continue;  // beyond the soft edge
      // A soft edge a fifth of the radius wide.
      const double edge = std::clamp((r - std::sqrt(d2)) / (0.2 * r) + 0.5, 0.0, 1.0);
      coverage = std::max(coverage, edge);
    }
  }
  return coverage;
}

}  // namespace benthic
