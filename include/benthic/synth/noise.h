#pragma once
// Deterministic procedural noise for synthetic scenes: everything is a pure function of the
// coordinates and a seed, so the same seed gives the same scene on any machine and any number
// of threads.
#include <cstdint>

namespace benthic {

// One splitmix64 round.
inline std::uint64_t HashMix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// A 64-bit hash of up to four integers and a seed (splitmix64 rounds). Inline: the renderer
// calls it for every sample.
inline std::uint64_t HashInts(std::uint64_t seed, std::int64_t a, std::int64_t b = 0,
                              std::int64_t c = 0, std::int64_t d = 0) {
  std::uint64_t h = HashMix(seed);
  h = HashMix(h ^ static_cast<std::uint64_t>(a));
  h = HashMix(h ^ static_cast<std::uint64_t>(b));
  h = HashMix(h ^ static_cast<std::uint64_t>(c));
  return HashMix(h ^ static_cast<std::uint64_t>(d));
}

// Uniform in [0, 1) from a hash.
inline double HashToUnit(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }
// A standard normal deviate from two hashes (Box-Muller).
double HashToGaussian(std::uint64_t h1, std::uint64_t h2);

// Gradient (Perlin-style) noise in 2D with a quintic fade: smooth, about [-1, 1], zero at
// lattice points. `seed` selects an independent field.
double GradientNoise2(std::uint64_t seed, double x, double y);
// Fractal sum of `octaves` noise layers, from wavelength `base_wavelength` down by `lacunarity`
// each, amplitudes falling by `gain`; normalised to about [-1, 1].
double Fbm2(std::uint64_t seed, double x, double y, double base_wavelength, int octaves,
            double lacunarity = 2.0, double gain = 0.5);
// Sparse dots: about `density` dots per square metre of radius up to `radius` (metres); returns
// the coverage in [0, 1] at (x, y).
double Speckles(std::uint64_t seed, double x, double y, double density, double radius);

}  // namespace benthic
