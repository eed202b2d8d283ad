// benthic-mesh: a triangle mesh of the surface from an oriented point cloud.
#include "benthic/core/logging.h"
#include "benthic/core/tool.h"
#include "benthic/mesh/mesh.h"

int main(int argc, char** argv) {
  benthic::MeshOptions options;
  const benthic::ToolInfo info = benthic::MeshToolInfo(options);
  return benthic::RunTool(argc, argv, info, options, [&](benthic::ToolContext& context) {
    const benthic::MeshSummary s = benthic::RunMesh(options, context);
    if (s.up_to_date) {
      spdlog::info("mesh: {} is up to date (same options and cloud); --force redoes it", s.output);
      return;
    }
    spdlog::info("mesh: {}", s.message);
    spdlog::info("mesh: wrote {}", s.output);
  });
}
