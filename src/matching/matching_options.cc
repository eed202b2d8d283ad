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
  r.Add("max-scale", &limits.max_scale_px,
        "stereo: coarser keypoints (SIFT scale in pixels) are not matched: their disparity is too "
        "loose for metric depth; 0: 8 px, times the image's larger side / 1360 px above that")
      .AtLeast(0);
  r.Add("max-angle", &band.max_angle_deg,
        "stereo: largest orientation difference (degrees) of a left and a right candidate")
      .Range(0, 180);
  r.Add("disparity-gradient", &band.gradient.enabled,
        "stereo: keep a match only when most matches around it agree with its disparity "
        "(disparity-gradient limit)");
  r.Add("gradient-radius", &limits.gradient_radius_px,
        "stereo: neighbourhood of the disparity-gradient check, in pixels; 0: 80 px, times the "
        "image's larger side / 1360 px above that")
      .AtLeast(0);
  r.Add("gradient-limit", &band.gradient.limit,
        "stereo: largest disparity change per pixel between neighbouring matches")
      .Positive();
  r.Add("photometric-check", &photometric.enabled,
        "stereo: keep a match only when the images' patches correlate best at its disparity "
        "(reads the images)");
  r.Add("photometric-min-ncc", &photometric.min_ncc,
        "stereo: the least normalised cross correlation of the patches at their best disparity")
      .Range(-1, 1);
  r.Add("photometric-max-offset", &limits.photometric_max_offset_px,
        "stereo: pixels between the patches' best disparity and the keypoints'; 0: 0.5 px, "
        "times the image's larger side / 1360 px above that")
      .AtLeast(0);
  r.Add("photometric-radius", &limits.photometric_radius_px,
        "stereo: patch half-size in pixels; 0: 2 px, times the image's larger side / 1360 px "
        "above that (rounded)")
      .Range(0, 64);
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
  if ((min_depth > 0 || max_depth > 0) && !(min_depth > 0 && max_depth > min_depth)) {
    throw BadInput("the depth range --min-depth " + std::to_string(min_depth) + " --max-depth " +
                   std::to_string(max_depth) +
                   " is empty: give 0 < min-depth < max-depth (or neither)");
  }
}

}  // namespace benthic
