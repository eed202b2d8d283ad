#include <cmath>

#include "benthic/core/error.h"
#include "benthic/matching/matching.h"

namespace benthic {

void MatchOptions::Register(OptionRegistry& r) {
  r.Add("stereo", &stereo,
        "stereo matching of each frame's left and right images with the calibrated epipolar "
        "geometry (the default in stereo projects; an error in mono projects)");
  r.Add("mono", &mono, "ignore the rig: match every image as an independent camera");
  r.Add("band", &band.band_px,
        "stereo: half-width in pixels of the band around the epipolar line (rectified rows)");
  r.Add("min-depth", &min_depth,
        "stereo: nearest scene depth in metres; with --max-depth 0 too, the range is estimated");
  r.Add("max-depth", &max_depth, "stereo: farthest scene depth in metres");
  r.Add("search-band", &search_band_px,
        "stereo: half-width in pixels of the first pass's band, which measures the calibration's "
        "row error (make it larger than that error)");
  r.Add("row-correction", &row_correction,
        "stereo: shift the band by the calibration's row error that the first pass measures");
  r.Add("stereo-ratio", &band.ratio, "stereo: ratio test among the candidates in the band");
  r.Add("stereo-mutual", &band.mutual, "stereo: keep only mutual best candidates");
  r.Add("stereo-max-distance", &band.max_distance,
        "stereo: descriptor distance limit, as a distance of unit descriptors (0 to 2)");
  r.Add("max-scale-ratio", &band.max_scale_ratio,
        "stereo: largest ratio of the SIFT scales of a left and a right candidate");
  r.Add("max-scale", &band.max_scale_px,
        "stereo: coarser keypoints (SIFT scale in pixels) are not matched: their disparity is too "
        "loose for metric depth");
  r.Add("max-angle", &band.max_angle_deg,
        "stereo: largest orientation difference (degrees) of a left and a right candidate");
  r.Add("disparity-gradient", &band.gradient.enabled,
        "stereo: keep a match only when most matches around it agree with its disparity "
        "(disparity-gradient limit)");
  r.Add("gradient-radius", &band.gradient.radius_px,
        "stereo: neighbourhood of the disparity-gradient check, in pixels");
  r.Add("gradient-limit", &band.gradient.limit,
        "stereo: largest disparity change per pixel between neighbouring matches");
  r.Add("photometric-check", &photometric.enabled,
        "stereo: keep a match only when the images' patches correlate best at its disparity "
        "(reads the images)");
  r.Add("photometric-min-ncc", &photometric.min_ncc,
        "stereo: the least normalised cross correlation of the patches at their best disparity");
  r.Add("photometric-max-offset", &photometric.max_offset_px,
        "stereo: pixels between the patches' best disparity and the keypoints'");
  r.Add("photometric-radius", &photometric.radius_px, "stereo: patch half-size in pixels");
  r.AddChoice("pairs", &pairs, {"exhaustive", "sequential", "retrieval"},
              "which frames are matched across the survey: all pairs, each with the next "
              "--overlap frames, or each with its --retrieval-k most similar (visual words)");
  r.Add("overlap", &overlap, "sequential: frames matched after each frame");
  r.Add("retrieval-k", &retrieval_k, "retrieval: most similar frames matched with each frame");
  r.Add("words", &vocabulary.words, "retrieval: visual words to learn");
  r.Add("all-images", &all_images,
        "stereo: match both images of each frame across frames (default: left images only)");
  r.Add("ratio", &descriptors.ratio, "across frames: Lowe's ratio test");
  r.Add("max-distance", &descriptors.max_distance,
        "across frames: descriptor distance limit, as a distance of unit descriptors (0 to 2)");
  r.Add("cross-check", &descriptors.cross_check, "across frames: keep only mutual nearest matches");
  r.Add("checks", &descriptors.checks, "across frames: FLANN leaves visited per query");
  r.Add("trees", &trees, "across frames: FLANN kd-trees per image");
  r.Add("max-error", &verify.max_error_px, "verification: inlier threshold in pixels");
  r.Add("confidence", &verify.confidence, "verification: USAC confidence");
  r.Add("max-iterations", &verify.max_iterations, "verification: USAC iteration cap");
  r.Add("min-inliers", &verify.min_inliers, "verification: fewer inliers leave a pair unverified");
  r.Add("seed", &seed,
        "seed of retrieval's k-means and FLANN's random choices (FLANN 1.9 also shuffles its "
        "trees from std::random_device, so matches across frames can differ slightly between runs)");
}

void MatchOptions::Check() const {
  const auto bad = [](const std::string& what) { throw BadInput(what); };
  const auto positive = [&](const char* name, double v) {
    if (!std::isfinite(v) || v <= 0) bad(std::string("--") + name + " is " + std::to_string(v) + "; it must be > 0");
  };
  const auto in_range = [&](const char* name, double v, double lo, double hi) {
    if (!std::isfinite(v) || v < lo || v > hi) {
      bad(std::string("--") + name + " is " + std::to_string(v) + "; it must be in [" +
          std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
  };
  if (stereo && mono) bad("--stereo and --mono exclude each other");
  positive("band", band.band_px);
  positive("search-band", search_band_px);
  positive("gradient-radius", band.gradient.radius_px);
  positive("gradient-limit", band.gradient.limit);
  in_range("photometric-min-ncc", photometric.min_ncc, -1.0, 1.0);
  positive("photometric-max-offset", photometric.max_offset_px);
  if (photometric.max_offset_px >= photometric.search_px) {
    bad("--photometric-max-offset is " + std::to_string(photometric.max_offset_px) +
        "; it must be below the search range, " + std::to_string(photometric.search_px) + " px");
  }
  if (photometric.radius_px < 1 || photometric.radius_px > 32) {
    bad("--photometric-radius is " + std::to_string(photometric.radius_px) + "; it must be 1 to 32");
  }
  if (!std::isfinite(band.max_scale_ratio) || band.max_scale_ratio < 1) {
    bad("--max-scale-ratio is " + std::to_string(band.max_scale_ratio) + "; it must be >= 1");
  }
  in_range("max-angle", band.max_angle_deg, 0.0, 180.0);
  positive("max-scale", band.max_scale_px);
  in_range("stereo-ratio", band.ratio, 0.0, 1.0);
  in_range("ratio", descriptors.ratio, 0.0, 1.0);
  in_range("max-distance", descriptors.max_distance, 0.0, 2.0);
  in_range("stereo-max-distance", band.max_distance, 0.0, 2.0);
  if (!std::isfinite(min_depth) || !std::isfinite(max_depth) || min_depth < 0 || max_depth < 0) {
    bad("--min-depth and --max-depth must be finite and >= 0");
  }
  if ((min_depth > 0 || max_depth > 0) && !(min_depth > 0 && max_depth > min_depth)) {
    bad("the depth range --min-depth " + std::to_string(min_depth) + " --max-depth " +
        std::to_string(max_depth) + " is empty: give 0 < min-depth < max-depth (or neither)");
  }
  if (overlap < 1) bad("--overlap is " + std::to_string(overlap) + "; it must be >= 1");
  if (retrieval_k < 1) bad("--retrieval-k is " + std::to_string(retrieval_k) + "; it must be >= 1");
  if (vocabulary.words < 16) bad("--words is " + std::to_string(vocabulary.words) + "; it must be >= 16");
  if (descriptors.checks < 1) bad("--checks must be >= 1");
  if (trees < 1 || trees > 32) bad("--trees is " + std::to_string(trees) + "; it must be 1 to 32");
  positive("max-error", verify.max_error_px);
  in_range("confidence", verify.confidence, 0.5, 0.999999);
  if (verify.max_iterations < 10) bad("--max-iterations must be >= 10");
  if (verify.min_inliers < 5) bad("--min-inliers is " + std::to_string(verify.min_inliers) + "; it must be >= 5");
}

}  // namespace benthic
