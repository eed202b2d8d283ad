#pragma once
// benthic-texture: a textured mesh from a mesh, the project's sparse model (its cameras) and its
// images. docs/texture.md describes each step.
//
// The steps, in order (one header each):
//   1. the input: the mesh (mesh/mesh.ply or --mesh, PLY or OBJ), the model's views and the
//      images they are read from (texture_input.h; mvs/workspace.h's ReadDenseInput)
//   2. visibility and observations: each face's candidate views by ray casting against the mesh
//      itself, with what each view sees of it: projected area, sharpness, colour, range
//      (observations.h)
//   3. photo-consistency: views whose colour for a face is an outlier against the others (a
//      fish, a particle in front of it) are dropped (photo_consistency.h)
//   4. the water column: attenuation and veiling light from a preset (--water model) or fitted
//      to the observations (--water estimate), and the lights' falloff across the image
//      (water_compensation.h, water_fit.h)
//   5. view selection: one view per face, a Markov random field solved by alpha-expansion
//      (view_selection.h, alpha_expansion.h)
//   6. patches: connected faces with the same view, and the seams between them (patches.h)
//   7. colour levelling: a smooth additive correction per patch vertex, one sparse least-squares
//      problem, then blending along the seams (levelling.h)
//   8. the atlas: each patch's chart cut from its view's image, packed into textures of at most
//      --max-texture-size, padded against bleeding (atlas_packing.h, texture_atlas.h)
//   9. the output: texture/mesh.obj + mesh.mtl + mesh_N.png, texture/mesh-colours.ply and
//      texture/report.json, written into a staging folder that replaces texture/ once complete
//      (texture_output.h)
#include <string>
#include <vector>

#include "benthic/core/options.h"
#include "benthic/core/project.h"
#include "benthic/core/tool.h"
#include "benthic/camera/rigid3d.h"
#include "benthic/texture/lights.h"
#include "benthic/texture/texture_atlas.h"
#include "benthic/texture/texture_input.h"
#include "benthic/texture/water_compensation.h"

namespace benthic {

struct TextureOptions {
  std::string mesh;                  // the mesh to texture; "" = <project>/mesh/mesh.ply
  std::string water = "none";        // none, model (a preset's coefficients), estimate (fitted)
  std::string water_type = "pure";   // --water model: the preset (pure, coastal, turbid)
  std::string attenuation;           // --water model: "R,G,B" per metre, over the preset's
  std::string veiling_light;         // --water model: "R,G,B" linear image units, over the preset's
  double exposure = 1;               // --water model: the camera's radiance-to-signal factor
  std::string lights;                // the rig's lights, "X,Y,Z;X,Y,Z" (left camera's frame, m);
                                     // "" = a light at each camera
  double light_beam_exponent = 0;    // cos^m of each light's beam off the rig's axis (0: none)
  std::string images = "auto";       // auto, original, corrected
  double gamma = 2.2;                // the camera's response: linear = value^gamma
  std::string data_term = "gmi";     // gmi (area x gradient magnitude) or area
  double smoothness = 0.3;           // the Potts weight of a face edge between two views
  int max_views = 10;                // candidate views kept per face (the best)
  double max_view_angle_deg = 75;    // views more oblique to a face are left out
  bool consistency = true;           // the photo-consistency test
  double consistency_tolerance = 1;  // its thresholds' factor (larger: fewer views rejected)
  bool levelling = true;             // global seam levelling
  double blend_width = 20;           // local blending along seams, pixels (0: off)
  int max_texture_size = 8192;       // atlas side, texels
  int padding = 4;                   // texels around each chart
  int fit_faces = 20000;             // --water estimate: faces whose every view the fit uses
  int falloff_degree = 4;            // the lights' falloff: a polynomial of this degree

  void Register(OptionRegistry& registry);
  void Check() const;  // the "R,G,B" and light options
  RigLights Lights() const;  // --lights and --light-beam-exponent, parsed
};

struct TextureSummary {
  std::string out_dir;
  std::size_t faces = 0, textured_faces = 0, patches = 0, atlases = 0;
  std::size_t rejected_views = 0;        // by the photo-consistency test
  double seam_step_before = 0;           // mean colour step across seams before levelling
  double seam_step_after = 0;            // and after levelling and blending
  std::string water;                     // the coefficients used, for the log
  std::size_t fit_observations = 0;      // --water model|estimate: the fit's observations
  double fit_residual = 0;               // and its weighted RMS residual (log units)
  bool up_to_date = false;               // nothing done: the last run's output is current
};

// Steps 2 to 8 on a mesh and views in memory (what RunTexture does after reading the project):
// the atlas, the water model used, and the figures. `mesh_name` names the mesh in messages.
// BadInput when no face is seen by any view, or a chart does not fit --max-texture-size.
struct TextureResult {
  Atlas atlas;
  WaterCompensation water;
  std::vector<Falloff> falloff;  // per view (empty with --water none)
  TextureSummary summary;
};
// `world_from_rig` per view places the rig's lights (a right image's rig is its frame's left
// camera); empty: each camera is its own rig.
TextureResult TextureMesh(const TriangleMesh& mesh, const std::string& mesh_name,
                          const std::vector<DenseView>& views, const ViewImageLoader& load,
                          const TextureOptions& options, ProgressSink& progress,
                          const std::vector<Rigid3d>& world_from_rig = {});

// Each view's world_from_rig in a model: its frame's rig pose, or its own camera's.
std::vector<Rigid3d> RigPosesOf(const DenseInput& input);

// --water model's coefficients: --water-type's preset, its veiling light times --exposure, with
// --attenuation and --veiling-light in their place when given (the falloff is fitted apart).
WaterCompensation ModelWater(const TextureOptions& options);

// The images `options.images` picks: auto takes the colour-corrected copies with --water none
// and the originals otherwise (the water model inverts what the camera recorded).
ViewImages TextureImages(const TextureOptions& options);

// The whole stage on a project: the input, TextureMesh, <project>/texture/. Nothing is done
// (up_to_date) when the last successful run had the same options and inputs and its output is
// there, unless --force.
TextureSummary RunTexture(const TextureOptions& options, const ToolContext& context);

// What a texture run consumes: the mesh file and the model's files and images (path, size and
// modification time of each).
std::string TextureInputsDigest(const Project& project, const TextureOptions& options);

// What of texture/ a complete run leaves, relative to the project (the textures beside them).
const std::vector<std::string>& TextureOutputFiles();

// benthic-texture as a tool: its name, stage, --help summary and, for --status, the digest of
// its inputs and what of its output is missing (`options` must outlive the result).
ToolInfo TextureToolInfo(const TextureOptions& options);

}  // namespace benthic
