#include "benthic/core/error.h"
#include "benthic/matching/matching.h"

namespace benthic {

void MatchOptions::Register(OptionRegistry& r) {
  r.Add("stereo", &stereo,
        "stereo matching of each frame's left and right images with the calibrated epipolar "
        "geometry (the default in stereo projects; an error in mono projects)");
  r.Add("mono", &mono, "ignore the rig: match every image as an independent camera");
  r.Add("band", &band.band_px,
        "stereo: half-width in pixels of the band around the epipolar line (rectified rows)")
      .Positive();
  r.Add("min-depth", &min_depth,
        "stereo: nearest scene depth in metres; with --max-depth 0 too, the range is estimated")
      .AtLeast(0);
  r.Add("max-depth", &max_depth, "stereo: farthest scene depth in metres").AtLeast(0);
  r.Add("search-band", &search_band_px,
        "stereo: half-width in pixels of the first pass's band, which measures the calibration's "
        "row error (make it larger than that error)")
      .Positive();
  r.Add("row-correction", &row_correction,
        "stereo: shift the band by the calibration's row error that the first pass measures");
  r.Add("stereo-ratio", &band.ratio, "stereo: ratio test among the candidates in the band")
      .Range(0, 1);
  r.Add("stereo-mutual", &band.mutual, "stereo: keep only mutual best candidates");
  r.Add("stereo-max-distance", &band.max_distance,
        "stereo: descriptor distance limit, as a distance of unit descriptors")
      .Range(0, 2);
  r.Add("max-scale-ratio", &band.max_scale_ratio,
        "stereo: largest ratio of the SIFT scales of a left and a right candidate")
      .AtLeast(1);
  r.Add("max-scale", &band.max_scale_px,
        "stereo: coarser keypoints (SIFT scale in pixels) are not matched: their disparity is too "
        "loose for metric depth")
      .Positive();
  r.Add("max-angle", &band.max_angle_deg,
        "stereo: largest orientation difference (degrees) of a left and a right candidate")
      .Range(0, 180);
  r.Add("disparity-gradient", &band.gradient.enabled,
        "stereo: keep a match only when most matches around it agree with its disparity "
        "(disparity-gradient limit)");
  r.Add("gradient-radius", &band.gradient.radius_px,
        "stereo: neighbourhood of the disparity-gradient check, in pixels")
      .Positive();
  r.Add("gradient-limit", &band.gradient.limit,
        "stereo: largest disparity change per pixel between neighbouring matches")
      .Positive();
  r.Add("photometric-check", &photometric.enabled,
        "stereo: keep a match only when the images' patches correlate best at its disparity "
        "(reads the images)");
  r.Add("photometric-min-ncc", &photometric.min_ncc,
        "stereo: the least normalised cross correlation of the patches at their best disparity")
      .Range(-1, 1);
  r.Add("photometric-max-offset", &photometric.max_offset_px,
        "stereo: pixels between the patches' best disparity and the keypoints'")
      .Positive();
  r.Add("photometric-radius", &photometric.radius_px, "stereo: patch half-size in pixels")
      .Range(1, 32);
  r.AddChoice("pairs", &pairs, {"exhaustive", "sequential", "retrieval"},
              "which frames are matched across the survey: all pairs, each with the next "
              "--overlap frames, or each with its --retrieval-k most similar (visual words)");
  r.Add("overlap", &overlap, "sequential: frames matched after each frame").AtLeast(1);
  r.Add("retrieval-k", &retrieval_k, "retrieval: most similar frames matched with each frame")
      .AtLeast(1);
  r.Add("words", &vocabulary.words, "retrieval: visual words to learn").AtLeast(16);
  r.Add("all-images", &all_images,
        "stereo: match both images of each frame across frames (default: left images only)");
  r.Add("ratio", &descriptors.ratio, "across frames: Lowe's ratio test").Range(0, 1);
  r.Add("max-distance", &descriptors.max_distance,
        "across frames: descriptor distance limit, as a distance of unit descriptors")
      .Range(0, 2);
  r.Add("cross-check", &descriptors.cross_check, "across frames: keep only mutual nearest matches");
  r.Add("checks", &descriptors.checks, "across frames: FLANN leaves visited per query")
      .AtLeast(1);
  r.Add("trees", &trees, "across frames: FLANN kd-trees per image").Range(1, 32);
  r.Add("max-error", &verify.max_error_px, "verification: inlier threshold in pixels").Positive();
  r.Add("confidence", &verify.confidence, "verification: USAC confidence").Range(0.5, 0.999999);
  r.Add("max-iterations", &verify.max_iterations, "verification: USAC iteration cap")
      .AtLeast(10);
  r.Add("min-inliers", &verify.min_inliers, "verification: fewer inliers leave a pair unverified")
      .AtLeast(5);
  r.Add("seed", &seed,
        "seed of retrieval's k-means and FLANN's random choices (FLANN 1.9 also shuffles its "
        "trees from std::random_device, so matches across frames can differ slightly between runs)");
}

void MatchOptions::Check() const {
  if (stereo && mono) throw BadInput("--stereo and --mono exclude each other");
  if (photometric.max_offset_px >= photometric.search_px) {
    throw BadInput("--photometric-max-offset is " + std::to_string(photometric.max_offset_px) +
                   "; it must be below the search range, " +
                   std::to_string(photometric.search_px) + " px");
  }
  if ((min_depth > 0 || max_depth > 0) && !(min_depth > 0 && max_depth > min_depth)) {
    throw BadInput("the depth range --min-depth " + std::to_string(min_depth) + " --max-depth " +
                   std::to_string(max_depth) +
                   " is empty: give 0 < min-depth < max-depth (or neither)");
  }
}

}  // namespace benthic
