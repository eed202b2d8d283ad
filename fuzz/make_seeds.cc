// Writes the seed corpus of every fuzz target: valid files of each format, made with benthic's
// own writers where it has one and written out by hand where the format is another program's
// (OpenCV's calibration files, COLMAP's text model, a config file). With a second argument, the
// real calibration files of ../shared/data's stereo-calib-opencv (when that folder exists) are
// added to the calibration seeds; they are read there and nothing of them is kept elsewhere.
//
// Usage: fuzz_make_seeds OUT_DIR [SHARED_DATA_DIR]
// Writes OUT_DIR/<target>/<seed> for the targets ply, obj, colmap_model, calibration, config
// and image_probe; exit 2 when OUT_DIR cannot be written.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "benthic/core/error.h"
#include "benthic/geometry/obj.h"
#include "benthic/geometry/ply.h"
#include "benthic/geometry/point_cloud.h"
#include "benthic/geometry/triangle_mesh.h"
#include "benthic/image/image_io.h"
#include "benthic/model/colmap_model.h"
#include "harness.h"

namespace fs = std::filesystem;

namespace {

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void Put(const fs::path& dir, const std::string& name, const std::string& bytes) {
  fs::create_directories(dir);
  std::ofstream out(dir / name, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw benthic::BadInput((dir / name).string() + ": cannot write the seed");
}

std::string Join(const std::vector<std::string>& files) {
  std::string joined;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (i > 0) joined += benthic::fuzz::kSeparator;
    joined += files[i];
  }
  return joined;
}

// A small tetrahedron with every optional vertex property.
benthic::TriangleMesh Tetrahedron() {
  benthic::TriangleMesh mesh;
  mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  return mesh;
}

benthic::PointCloud Cloud() {
  benthic::PointCloud cloud;
  for (int i = 0; i < 6; ++i) {
    cloud.positions.push_back({0.1 * i, std::sin(i), 1.0 + 0.01 * i});
    cloud.normals.push_back({0, 0, -1});
    cloud.colours.push_back({0.15f * static_cast<float>(i), 0.4f, 0.8f});
    cloud.confidences.push_back(0.5f);
    cloud.scales.push_back(0.002f * static_cast<float>(i + 1));
    const std::uint32_t views[] = {0, static_cast<std::uint32_t>(i % 3 + 1)};
    cloud.AddViews(views);
  }
  return cloud;
}

void PlySeeds(const fs::path& out, const fs::path& scratch) {
  const fs::path cloud_ply = scratch / "cloud.ply";
  benthic::PointCloud cloud = Cloud();
  benthic::WritePointCloud(cloud_ply, cloud, {"benthic-fuzz seed"});
  benthic::WriteVisibility(cloud_ply.string() + ".vis", cloud);
  Put(out, "cloud-with-visibility",
      Join({Slurp(cloud_ply), Slurp(cloud_ply.string() + ".vis")}));
  Put(out, "cloud", Slurp(cloud_ply));

  const fs::path mesh_ply = scratch / "mesh.ply";
  benthic::WriteMeshPly(mesh_ply, Tetrahedron());
  Put(out, "mesh", Slurp(mesh_ply));
  for (const auto format : {benthic::PlyFormat::kAscii, benthic::PlyFormat::kBinaryBigEndian}) {
    benthic::PlyData data = benthic::ReadPly(mesh_ply);
    data.format = format;
    const fs::path other = scratch / "other.ply";
    benthic::WritePly(other, data);
    Put(out, format == benthic::PlyFormat::kAscii ? "mesh-ascii" : "mesh-big-endian",
        Slurp(other));
  }
  Put(out, "every-type",
      "ply\nformat ascii 1.0\ncomment types\nelement vertex 2\nproperty char a\n"
      "property uchar b\nproperty short c\nproperty ushort d\nproperty int e\nproperty uint f\n"
      "property float x\nproperty double y\nproperty float32 z\n"
      "element face 1\nproperty list uint8 int32 vertex_indices\nend_header\n"
      "-1 2 -3 4 -5 6 0.5 1.5 2.5\n1 2 3 4 5 6 7 8 9\n3 0 1 1\n");
}

void ObjSeeds(const fs::path& out, const fs::path& scratch) {
  const fs::path obj = scratch / "mesh.obj";
  benthic::WriteObj(obj, Tetrahedron());
  Put(out, "written", Slurp(obj));
  Put(out, "textured",
      Join({"# textured square\nmtllib input.mtl\nv 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 1 1 0 0 0 1\n"
            "v 0 1 0 1 1 1\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl stone\n"
            "f 1/1/1 2/2/1 3/3/1 4/4/1\nf -4//1 -2//1 -1//1\r\n",
            "newmtl stone\nKd 0.8 0.7 0.6\nmap_Kd atlas.png\n"}));
}

void ColmapSeeds(const fs::path& out, const fs::path& scratch) {
  const std::string cameras =
      "# Camera list\n1 OPENCV 640 480 500 501 320 240 0.01 -0.002 0 0\n"
      "2 PINHOLE 640 480 502 500 321 239\n3 SIMPLE_RADIAL 320 240 250 160 120 0.05\n";
  const std::string images =
      "# Image list\n1 1 0 0 0 0 0 0 1 left/0000.png\n100 200 1 300 100 2\n"
      "2 1 0 0 0 -0.1 0 0 2 right/0000.png\n110 190 1 400 100 -1\n";
  const std::string points =
      "# 3D point list\n1 0.1 0.2 2 10 20 30 0.5 1 0 2 0\n2 -0.3 0.1 2.5 1 2 3 0.25 1 1\n";
  const std::string rig =
      "benthic-rig 1\nRIG 1 1 2 1 0 0 0 -0.1 0 0\nFRAME 1 1 1 2 1 0 0 0 0 0 0\n";
  Put(out, "text-stereo", "t" + Join({cameras, images, points, rig}));
  Put(out, "text-mono", "t" + Join({cameras, images, points}));

  const fs::path text = scratch / "text-model";
  fs::create_directories(text);
  Put(text, "cameras.txt", cameras);
  Put(text, "images.txt", images);
  Put(text, "points3D.txt", points);
  const fs::path binary = scratch / "binary-model";
  benthic::WriteColmapBinaryModel(binary, benthic::ReadColmapTextModel(text));
  Put(out, "binary",
      "b" + Join({Slurp(binary / "cameras.bin"), Slurp(binary / "images.bin"),
                  Slurp(binary / "points3D.bin")}));
}

std::string Matrix(const std::string& name, int rows, int cols, const std::string& values) {
  return name + ": !!opencv-matrix\n   rows: " + std::to_string(rows) +
         "\n   cols: " + std::to_string(cols) + "\n   dt: d\n   data: [ " + values + " ]\n";
}

void CalibrationSeeds(const fs::path& out, const fs::path& shared) {
  const std::string k = "700, 0, 320, 0, 700, 240, 0, 0, 1";
  const std::string intrinsics = "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n" +
                                 Matrix("K1", 3, 3, k) + Matrix("D1", 1, 5, "0.1, -0.2, 0, 0, 0") +
                                 Matrix("K2", 3, 3, k) + Matrix("D2", 1, 5, "0.1, -0.2, 0, 0, 0");
  const std::string extrinsics = "%YAML:1.0\n---\n" + Matrix("R", 3, 1, "0.001, 0.002, 0") +
                                 Matrix("T", 3, 1, "-60, 0.5, 0.1");
  // Settings byte (calibration_fuzz.cc): bit 1 a second file, bit 3 millimetres.
  Put(out, "yaml-two-files-mm", std::string(1, char(2 | 8)) + Join({intrinsics, extrinsics}));
  std::string one = intrinsics + Matrix("R", 3, 3, "1, 0, 0, 0, 1, 0, 0, 0, 1") +
                    Matrix("T", 3, 1, "-0.06, 0, 0");
  Put(out, "yaml-one-file", std::string(1, char(0)) + one);
  Put(out, "yaml-mono-no-size",
      std::string(1, char(4)) + "%YAML:1.0\n---\n" + Matrix("camera_matrix", 3, 3, k) +
          Matrix("distortion_coefficients", 1, 4, "0, 0, 0, 0"));
  Put(out, "xml-one-file",
      std::string(1, char(1)) +
          "<?xml version=\"1.0\"?>\n<opencv_storage>\n<image_width>640</image_width>\n"
          "<image_height>480</image_height>\n<K1 type_id=\"opencv-matrix\"><rows>3</rows>"
          "<cols>3</cols><dt>d</dt><data>700 0 320 0 700 240 0 0 1</data></K1>\n"
          "<K2 type_id=\"opencv-matrix\"><rows>3</rows><cols>3</cols><dt>d</dt>"
          "<data>700 0 320 0 700 240 0 0 1</data></K2>\n"
          "<D1 type_id=\"opencv-matrix\"><rows>1</rows><cols>4</cols><dt>d</dt>"
          "<data>0 0 0 0</data></D1>\n<D2 type_id=\"opencv-matrix\"><rows>1</rows>"
          "<cols>4</cols><dt>d</dt><data>0 0 0 0</data></D2>\n"
          "<R type_id=\"opencv-matrix\"><rows>3</rows><cols>1</cols><dt>d</dt>"
          "<data>0 0 0</data></R>\n<T type_id=\"opencv-matrix\"><rows>3</rows><cols>1</cols>"
          "<dt>d</dt><data>-0.06 0 0</data></T>\n</opencv_storage>\n");
  const fs::path real = shared / "stereo-calib-opencv" / "intrinsics.yml";
  if (!shared.empty() && fs::is_regular_file(real))
    Put(out, "opencv-sample-intrinsics", std::string(1, char(4)) + Slurp(real));
}

void ConfigSeeds(const fs::path& out) {
  Put(out, "top-level", "threads: 2\nforce: true\nprogress: none\nmax-error: 2.5\n");
  Put(out, "sections",
      "log-level: warn\niterations: 20\nsfm:\n  ratio: 0.7\n  engine: patchmatch\n"
      "  images: [left/0000.png, right/0000.png]\nmvs:\n  anything: 1\n");
  Put(out, "types", "refine: yes\nlabel: \"dive 3\"\nimages: one\nsigma: -1e-3\nlevels: 0\n");
}

void ImageSeeds(const fs::path& out, const fs::path& scratch) {
  // The first byte picks the extension (image_probe_fuzz.cc's order).
  const char* extensions[] = {".png", ".jpg", ".tif", ".pgm", ".ppm", ".bmp"};
  std::vector<std::uint8_t> pixels(8 * 6 * 3);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<std::uint8_t>(i * 7);
  for (int e = 0; e < 6; ++e) {
    const int channels = e == 3 ? 1 : 3;
    const fs::path file = scratch / (std::string("image") + extensions[e]);
    benthic::WriteImage8(file, pixels.data(), 8, 6, channels);
    Put(out, std::string("image") + extensions[e], std::string(1, char(e)) + Slurp(file));
  }
  std::vector<float> depth(8 * 6, 1.5f);
  const fs::path exr = scratch / "depth.exr";
  benthic::WriteImageFloat(exr, depth.data(), 8, 6, 1);
  Put(out, "depth.exr", std::string(1, char(6)) + Slurp(exr));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: fuzz_make_seeds OUT_DIR [SHARED_DATA_DIR]\n");
    return 2;
  }
  const fs::path out = argv[1];
  const fs::path shared = argc == 3 ? fs::path(argv[2]) : fs::path();
  try {
    const fs::path scratch = benthic::fuzz::ScratchDir();
    PlySeeds(out / "ply", scratch);
    ObjSeeds(out / "obj", scratch);
    ColmapSeeds(out / "colmap_model", scratch);
    CalibrationSeeds(out / "calibration", shared);
    ConfigSeeds(out / "config");
    ImageSeeds(out / "image_probe", scratch);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_make_seeds: %s\n", e.what());
    return 2;
  }
  std::printf("fuzz_make_seeds: seeds written to %s\n", out.c_str());
  return 0;
}
