// benthic-texture: a textured mesh from a mesh, a project's sparse model and its images.
#include "benthic/core/logging.h"
#include "benthic/core/tool.h"
#include "benthic/texture/texture.h"

int main(int argc, char** argv) {
  benthic::TextureOptions options;
  const benthic::ToolInfo info = benthic::TextureToolInfo(options);
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::TextureSummary s = benthic::RunTexture(options, context);
    if (s.up_to_date) return;
    spdlog::info("texture: {} of {} faces textured, {} patches, {} textures, {} views dropped "
                 "as inconsistent", s.textured_faces, s.faces, s.patches, s.atlases,
                 s.rejected_views);
    spdlog::info("texture: water {}", s.water);
    if (s.seam_step_before > 0) {
      spdlog::info("texture: mean colour step across seams {:.4f} before levelling, {:.4f} after",
                   s.seam_step_before, s.seam_step_after);
    }
    spdlog::info("texture: wrote {}/mesh.obj", s.out_dir);
  });
}
