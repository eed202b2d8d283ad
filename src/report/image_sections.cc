// Sections "thumbnails" and "mesh-view": the survey's images and the mesh, as PNGs beside the
// page (report/report.h).
#include <filesystem>

#include "benthic/core/error.h"
#include "benthic/geometry/triangle_mesh.h"
#include "benthic/image/image.h"
#include "benthic/report/rasters.h"
#include "benthic/report/html.h"
#include "sections.h"

namespace benthic::report_detail {
namespace {
namespace fs = std::filesystem;

// The first, middle and last frames (fewer when there are fewer).
std::vector<std::size_t> ThumbnailFrames(std::size_t n) {
  std::vector<std::size_t> picks;
  for (const std::size_t i : {std::size_t{0}, n / 2, n - 1}) {
    if (n > 0 && (picks.empty() || picks.back() != i)) picks.push_back(i);
  }
  return picks;
}

// The image's thumbnail written to report/thumbs/<file>, as an <img>; or why not.
std::string ThumbnailCell(const ReportInputs& in, const std::string& source,
                          const std::string& file) {
  try {
    const RgbRaster thumb = Thumbnail(ReadImage(source), in.options.thumbnail_width);
    WriteRaster((fs::path(in.report_dir) / "thumbs" / file).string(), thumb);
    return Img("thumbs/" + file, source);
  } catch (const BadInput& e) {
    return NotAvailable(e.what());
  }
}

}  // namespace

std::string ThumbnailsSection(const ReportInputs& in) {
  const std::vector<FrameRow> frames = in.db.Db().ReadFrames();
  if (frames.empty()) return NotAvailable("the project has no frames");
  std::map<ImageId, ImageRow> images;
  for (const ImageRow& image : in.db.Db().ReadImages()) images[image.image_id] = image;
  const std::map<ImageId, std::string> colour = in.db.VariantPaths("colour");
  std::vector<std::vector<std::string>> rows;
  for (const std::size_t i : ThumbnailFrames(frames.size())) {
    const ImageRow& image = images.at(frames[i].left_image_id);
    const std::string stem = "frame-" + std::to_string(i);
    const auto corrected = colour.find(image.image_id);
    rows.push_back({Escape(image.name) + " (frame " + std::to_string(i + 1) + " of " +
                        std::to_string(frames.size()) + ")",
                    ThumbnailCell(in, in.db.ImagePath(image), stem + "-original.png"),
                    corrected == colour.end()
                        ? NotAvailable("no colour-corrected copy (benthic-colour has not run)")
                        : ThumbnailCell(in, corrected->second, stem + "-colour.png")});
  }
  return "<p>The left (or only) image of the first, middle and last frames, as taken and as "
         "benthic-colour corrected it (the image_variants \"colour\").</p>\n" +
         Table({"frame", "original", "colour-corrected"}, rows, true);
}

std::string MeshViewSection(const ReportInputs& in) {
  std::string relative = "texture/mesh-colours.ply";
  if (!fs::is_regular_file(in.Path(relative))) relative = "mesh/mesh.ply";
  if (!fs::is_regular_file(in.Path(relative))) {
    return NotAvailable("there is no mesh yet (texture/mesh-colours.ply from benthic-texture, "
                        "mesh/mesh.ply from benthic-mesh)");
  }
  const TriangleMesh mesh = ReadMeshPly(in.Path(relative));
  if (!mesh.IsMesh()) return NotAvailable(relative + " has no faces");
  WriteRaster((fs::path(in.report_dir) / "mesh-view.png").string(),
              RenderMeshView(mesh, in.view, in.options.map_size));
  return "<figure id=\"mesh-render\">" + Img("mesh-view.png", relative + " seen from above") +
         "<figcaption>" + Escape(relative) + " (" + std::to_string(mesh.vertices.size()) +
         " vertices, " + std::to_string(mesh.faces.size()) + " faces) seen from above, "
         "orthographic, ray cast and shaded by its faces' slope; " +
         (mesh.HasColour() ? "its vertex colours" : "coloured by depth (no vertex colours): "
                                                    "sand nearest, blue furthest") +
         ".</figcaption></figure>\n";
}

}  // namespace benthic::report_detail
