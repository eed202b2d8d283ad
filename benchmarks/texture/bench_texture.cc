// A helper of benchmarks/texture/run.sh: gives a project made from a benthic-synth survey the
// survey's exact cameras as its sparse model (model/true_model.h), so that benthic-texture is
// judged on the true mesh and poses alone.
//
//   bench_texture true-model PROJECT SURVEY    writes PROJECT/sparse/ (COLMAP text + rig.txt)
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "benthic/core/project.h"
#include "benthic/model/colmap_model.h"
#include "benthic/model/true_model.h"

int main(int argc, char** argv) {
  if (argc != 4 || std::string(argv[1]) != "true-model") {
    std::fprintf(stderr, "usage: bench_texture true-model PROJECT SURVEY\n");
    return 2;
  }
  try {
    const benthic::Project project = benthic::Project::Open(argv[2]);
    const benthic::Reconstruction model = benthic::TruePoseModel(project, argv[3]);
    benthic::WriteColmapTextModel((std::filesystem::path(argv[2]) / "sparse").string(), model);
    std::printf("%s/sparse: %zu images posed by %s/gt/poses.txt\n", argv[2], model.images.size(),
                argv[3]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_texture: %s\n", e.what());
    return 2;
  }
  return 0;
}
