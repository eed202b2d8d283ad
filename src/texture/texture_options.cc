#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "benthic/core/error.h"
#include "benthic/texture/texture.h"
#include "benthic/water/water.h"

namespace benthic {
namespace {

// The finite numbers of a list separated by `separator`; nothing when an item is not one.
std::optional<std::vector<double>> Numbers(const std::string& text, char separator) {
  std::vector<double> numbers;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, separator)) {
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      return std::nullopt;
    }
    if (item.find_first_not_of(" \t", used) != std::string::npos || !std::isfinite(value)) {
      return std::nullopt;
    }
    numbers.push_back(value);
  }
  return numbers;
}

// "R,G,B" as three finite numbers, not negative; BadInput naming the option otherwise.
Rgb ParseRgb(const std::string& text, const std::string& option) {
  const std::optional<std::vector<double>> n = Numbers(text, ',');
  if (!n || n->size() != 3 || *std::min_element(n->begin(), n->end()) < 0) {
    throw BadInput("--" + option + " " + text + ": expected three finite numbers, not negative, "
                   "as R,G,B (e.g. 0.35,0.036,0.015)");
  }
  return {(*n)[0], (*n)[1], (*n)[2]};
}

}  // namespace

void TextureOptions::Register(OptionRegistry& r) {
  r.Add("mesh", &mesh, "the mesh to texture (PLY or OBJ); default <project>/mesh/mesh.ply");
  r.AddChoice("water", &water, {"none", "model", "estimate"},
              "water-column compensation per texel from its range: none; model (attenuation and "
              "veiling light of --water-type, or --attenuation/--veiling-light); estimate (fitted "
              "per channel to the mesh's own observations, with the lights' falloff)");
  r.AddChoice("water-type", &water_type, WaterPresetNames(),
              "--water model: the water preset whose coefficients are used");
  r.Add("attenuation", &attenuation,
        "--water model: attenuation R,G,B per metre, in place of the preset's");
  r.Add("veiling-light", &veiling_light,
        "--water model: veiling light R,G,B in the images' linear units, in place of the preset's "
        "times --exposure");
  r.Add("exposure", &exposure,
        "--water model: the camera's radiance-to-signal factor, which scales the preset's veiling "
        "light into the images' units")
      .Positive();
  r.Add("lights", &lights,
        "the rig's lights for the water model, X,Y,Z;X,Y,Z (metres, in the left camera's frame, "
        "pointing along its axis); empty: a light at each camera");
  r.Add("light-beam-exponent", &light_beam_exponent,
        "each light's beam falls as cos^m of the angle off its axis (0: no beam; the falloff fit "
        "takes it)")
      .Range(0, 100);
  r.AddChoice("images", &images, {"auto", "original", "corrected"},
              "the images texels come from: corrected (benthic-colour's copies where they exist), "
              "original, or auto (corrected with --water none, else original)");
  r.Add("gamma", &gamma, "the camera's response: linear = (value/max)^gamma").Range(1, 4);
  r.AddChoice("data-term", &data_term, {"gmi", "area"},
              "view selection's data term: gmi (projected area x gradient magnitude: close, "
              "frontal, sharp) or area (projected area)");
  r.Add("smoothness", &smoothness,
        "view selection: the cost of a face edge between two views (the data cost is in [0, 1])")
      .AtLeast(0);
  r.Add("max-views", &max_views, "candidate views kept per face (its best)").Range(1, 64);
  r.Add("max-view-angle", &max_view_angle_deg,
        "views more oblique than this to a face (degrees off its normal) are not candidates")
      .Above(0)
      .Below(90);
  r.Add("consistency", &consistency,
        "drop a face's views whose colour is an outlier against its other views (fish, particles)");
  r.Add("consistency-tolerance", &consistency_tolerance,
        "the photo-consistency test's thresholds' factor (larger: fewer views dropped)")
      .Positive();
  r.Add("levelling", &levelling, "global seam levelling of the patches' colours");
  r.Add("blend-width", &blend_width,
        "local blending along seams: the band's width on each side (pixels; 0: off)")
      .Range(0, 200);
  r.Add("max-texture-size", &max_texture_size, "the largest texture side (texels)")
      .Range(16, 32768);
  r.Add("padding", &padding, "texels around each chart against bleeding").Range(0, 64);
  r.Add("fit-faces", &fit_faces, "--water estimate: faces whose every view the fit uses")
      .Range(100, 10000000);
  r.Add("falloff-degree", &falloff_degree,
        "the lights' falloff across the image: a polynomial of this degree (0: none)")
      .Range(0, 6);
}

void TextureOptions::Check() const {
  if (!attenuation.empty()) ParseRgb(attenuation, "attenuation");
  if (!veiling_light.empty()) ParseRgb(veiling_light, "veiling-light");
  Lights();
}

RigLights TextureOptions::Lights() const {
  RigLights rig;
  rig.beam_exponent = light_beam_exponent;
  std::istringstream in(lights);
  std::string light;
  while (std::getline(in, light, ';')) {
    const std::optional<std::vector<double>> xyz = Numbers(light, ',');
    if (!xyz || xyz->size() != 3 || static_cast<int>(rig.positions.size()) == kMaxLights) {
      throw BadInput("--lights " + lights + ": expected up to " + std::to_string(kMaxLights) +
                     " lights as X,Y,Z;X,Y,Z (finite numbers, metres in the left camera's frame)");
    }
    rig.positions.emplace_back((*xyz)[0], (*xyz)[1], (*xyz)[2]);
  }
  return rig;
}

WaterCompensation ModelWater(const TextureOptions& o) {
  const WaterProperties preset = WaterPreset(o.water_type);
  WaterCompensation w;
  w.mode = "model";
  w.attenuation = o.attenuation.empty() ? preset.attenuation : ParseRgb(o.attenuation, "attenuation");
  if (o.veiling_light.empty()) {
    for (int c = 0; c < 3; ++c) w.veiling[c] = o.exposure * preset.backscatter[c];
  } else {
    w.veiling = ParseRgb(o.veiling_light, "veiling-light");
  }
  return w;
}

}  // namespace benthic
