#include "benthic/image/image_probe.h"

#include <OpenImageIO/imageio.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "benthic/core/database.h"
#include "benthic/core/error.h"
#include "oiio_read.h"

namespace benthic {
namespace {

constexpr double kMaxPixels = 2147483648.0;  // 2^31

double GigaBytes(double bytes) { return bytes / (1024.0 * 1024 * 1024); }

// The EXIF focal length tags of a header (docs/init.md: the default camera).
void ReadFocalLengthTags(const OIIO::ImageSpec& spec, ImageInfo& info) {
  info.focal_length_mm = spec.get_float_attribute("Exif:FocalLength", 0);
  info.focal_length_35mm = spec.get_float_attribute("Exif:FocalLengthIn35mmFilm", 0);
  const double resolution = spec.get_float_attribute("Exif:FocalPlaneXResolution", 0);
  const int unit = spec.get_int_attribute("Exif:FocalPlaneResolutionUnit", 2);
  const double unit_mm = unit == 3 ? 10.0 : unit == 4 ? 1.0 : 25.4;  // 2 (or unknown): inch
  info.focal_plane_px_per_mm = resolution > 0 ? resolution / unit_mm : 0;
  info.exif_width = spec.get_int_attribute("Exif:PixelXDimension", 0);
}

}  // namespace

void CheckDecodable(const std::string& path, long long width, long long height, int channels,
                    int bytes_per_sample) {
  const double pixels = static_cast<double>(width) * static_cast<double>(height);
  const double bytes = pixels * channels * bytes_per_sample;
  const double memory = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * ::sysconf(_SC_PAGE_SIZE);
  if (pixels <= kMaxPixels && (memory <= 0 || bytes <= memory)) return;
  char text[160];
  std::snprintf(text, sizeof text, "%.1f GB to decode, this machine has %.1f GB",
                GigaBytes(bytes), GigaBytes(memory));
  throw BadInput(path + ": the header declares " + std::to_string(width) + " x " +
                 std::to_string(height) + " pixels x " + std::to_string(channels) +
                 " channels (" + text + "; at most 2^31 pixels): a damaged header, or an image "
                 "too large for benthic");
}

bool HasImageExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  static const char* kExtensions[] = {".jpg", ".jpeg", ".png", ".tif", ".tiff",
                                      ".bmp", ".pgm",  ".ppm", ".pnm", ".exr"};
  return std::any_of(std::begin(kExtensions), std::end(kExtensions),
                     [&](const char* e) { return ext == e; });
}

ImageInfo ProbeImage(const std::string& path, VerifyLevel level) {
  auto in = OpenImageInput(path);
  const OIIO::ImageSpec& spec = in->spec();
  ImageInfo info;
  info.width = spec.width;
  info.height = spec.height;
  info.channels = spec.nchannels;
  info.format = in->format_name();
  info.bits_per_sample = static_cast<int>(spec.format.size() * 8);
  if (info.width <= 0 || info.height <= 0 || info.channels <= 0) {
    throw BadInput(path + ": the image header gives an empty image (" +
                   std::to_string(info.width) + "x" + std::to_string(info.height) + ")");
  }
  CheckDecodable(path, info.width, info.height, info.channels, sizeof(float));  // ReadImage's
  ReadFocalLengthTags(spec, info);
  if (level == VerifyLevel::kFull) {
    std::vector<unsigned char> pixels(static_cast<std::size_t>(spec.width) * spec.height *
                                      spec.nchannels);
    ReadAllPixels(*in, path, OIIO::TypeDesc::UINT8, pixels.data());
  } else {
    in->close();
  }
  return info;
}

void CheckImageSize(const std::string& path, int width, int height, const ExpectedSize& expected) {
  if (width == expected.width && height == expected.height) return;
  throw BadInput(path + ": the image is " + std::to_string(width) + " x " +
                 std::to_string(height) + " pixels but " + expected.camera + " is " +
                 std::to_string(expected.width) + " x " + std::to_string(expected.height) +
                 ": the image was replaced after " + expected.since +
                 "; put the original back, or make the project again");
}

std::map<ImageId, ExpectedSize> CameraSizes(const Database& db) {
  std::map<CameraId, CameraRow> cameras;
  for (CameraRow& row : db.ReadCameras()) cameras.emplace(row.camera_id, std::move(row));
  std::map<ImageId, ExpectedSize> sizes;
  for (const ImageRow& image : db.ReadImages()) {
    const auto camera = cameras.find(image.camera_id);
    if (camera == cameras.end()) continue;
    ExpectedSize& size = sizes[image.image_id];
    size.width = camera->second.width;
    size.height = camera->second.height;
    size.camera = "its camera (" + image.name + " in the project)";
  }
  return sizes;
}

void CheckImagesFitTheirCameras(const Database& db, const std::map<ImageId, std::string>& paths) {
  const std::map<ImageId, ExpectedSize> sizes = CameraSizes(db);
  for (const auto& [id, path] : paths) {
    const auto size = sizes.find(id);
    if (size == sizes.end()) continue;
    ImageInfo info;
    try {
      info = ProbeImage(path);
    } catch (const BadInput&) {
      continue;  // unreadable: the stage reports it when it decodes the image
    }
    CheckImageSize(path, info.width, info.height, size->second);
  }
}

}  // namespace benthic
