#pragma once
// Deterministic procedural noise for synthetic scenes: everything is a pure function of the
// coordinates and a seed, so the same seed gives the same scene on any machine and any number
// of threads.
#include <cstdint>

namespace benthic {

// A 64-bit hash of up to four integers and a seed (splitmix64 rounds).
std::uint64_t HashInts(std::uint64_t seed, std::int64_t a, std::int64_t b = 0, std::int64_t c = 0,
                       std::int64_t d = 0);
// Uniform in [0, 1) from a hash.
double HashToUnit(std::uint64_t h);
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
