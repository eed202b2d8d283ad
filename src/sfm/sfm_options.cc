#include "benthic/sfm/sfm.h"

namespace benthic {

void SfmOptions::Register(OptionRegistry& r) {
  r.AddChoice("mode", &mode, {"auto", "stereo", "mono"},
              "stereo: one rig pose per frame with the calibrated baseline (metric); mono: every "
              "image its own camera (arbitrary scale); auto: the project's mode");
  r.Add("import-colmap", &import_colmap,
        "import this COLMAP sparse model folder (text or binary) into sparse/ instead of mapping");
  r.Add("scale-bars", &scale_bars,
        "a scale-bars file (format in docs/sfm.md; benthic-synth --scale-bars writes one): bars "
        "of known length marked in the images; the model is scaled so that their measured "
        "lengths agree with the true ones (points, cameras and the rig's baseline)");
  r.Add("all-models", &all_models,
        "also write the models other than the largest to sparse/models/<n>/");
  r.Add("colours", &colours,
        "colour the points from the images (the colour-corrected copies where they exist)");
  r.Add("min-pair-inliers", &correspondences.min_inliers,
        "image pairs with fewer verified matches are not used")
      .AtLeast(1);
  r.Add("min-inliers", &mapper.registration.min_inliers,
        "fewest 2D-3D inliers that register a frame")
      .AtLeast(4);
  r.Add("max-error", &mapper.triangulation.max_error_px,
        "largest reprojection error (pixels) of an observation kept in the model")
      .Positive();
  r.Add("pnp-error", &mapper.registration.max_error_px,
        "RANSAC threshold (pixels) of the PnP registration")
      .Positive();
  r.Add("pnp-iterations", &mapper.registration.ransac_iterations, "PnP RANSAC iterations")
      .AtLeast(1);
  r.Add("min-angle", &mapper.triangulation.min_angle_deg,
        "smallest angle (degrees) between two rays of a triangulated point")
      .AtLeast(0);
  r.Add("init-min-points", &mapper.init_min_points, "fewest points of a model's start")
      .AtLeast(5);
  r.Add("init-min-angle", &mapper.init_min_angle_deg,
        "mono: least median triangulation angle (degrees) of a two-view start")
      .Positive();
  r.Add("local-frames", &mapper.local_frames,
        "neighbouring frames adjusted with each newly registered frame")
      .AtLeast(0);
  r.Add("interim-tolerance", &mapper.interim_tolerance,
        "relative cost change that ends the bundle adjustments while a model grows (local, and "
        "the periodic global ones); the model's last global adjustment ends at 1e-6")
      .Above(0)
      .Below(1);
  r.Add("global-growth", &mapper.global_growth,
        "a global bundle adjustment each time the model grows by this factor")
      .Above(1);
  r.Add("max-attempts", &mapper.max_attempts, "registration attempts of a frame").AtLeast(1);
  r.Add("max-models", &mapper.max_models, "models started before the rest is given up")
      .AtLeast(1);
  r.Add("min-model-frames", &mapper.min_model_frames, "smaller models are dropped").AtLeast(1);
  r.Add("ba-loss", &mapper.bundle.loss_px, "scale of bundle adjustment's Cauchy loss, pixels")
      .Positive();
  r.Add("ba-scale-sigma", &mapper.bundle.scale_sigma_px,
        "bundle adjustment divides an observation's residual by max(1, its keypoint's scale / "
        "this, pixels): keypoints of coarse scales weigh less; 0 weighs all alike")
      .AtLeast(0);
  r.Add("ba-iterations", &mapper.bundle.max_iterations,
        "Levenberg-Marquardt iterations of each bundle adjustment")
      .AtLeast(1);
  r.Add("refine-intrinsics", &mapper.bundle.refine_intrinsics,
        "cameras with a given calibration: adjust fx, fy and the distortion coefficients in "
        "bundle adjustment, each held near the calibration by a Gaussian prior (--focal-prior, "
        "--distortion-prior); the principal point stays. Guessed cameras are self-calibrated "
        "without priors whatever this says");
  r.Add("focal-prior", &mapper.bundle.focal_prior,
        "--refine-intrinsics: the prior's standard deviation of fx and fy, as a fraction of "
        "the calibrated value (0.005: 0.5 %, 7 px at f = 1400 px)")
      .Positive();
  r.Add("distortion-prior", &mapper.bundle.distortion_prior,
        "--refine-intrinsics: the prior's standard deviation of each distortion coefficient "
        "(k1, k2, p1, p2, ...: OpenCV's, unitless, on normalised image coordinates)")
      .Positive();
  r.Add("self-calibrate", &mapper.self_calibration.all,
        "self-calibrate every camera, the given calibrations only a start (what the "
        "calibration check suggests when a calibration does not fit); cameras benthic-init "
        "guessed (no calibration) are self-calibrated without it");
  r.Add("refine-principal-point", &mapper.self_calibration.principal_point,
        "self-calibration: also the principal point (with the distortion; often poorly "
        "constrained, which the log and statistics.json then say)");
  r.Add("self-calibration-frames", &mapper.self_calibration.focal_min_frames,
        "self-calibration: the focal length moves once the model has this many frames")
      .AtLeast(2);
  r.Add("self-calibration-points", &mapper.self_calibration.distortion_min_points,
        "self-calibration: k1, k2, p1, p2 (and the principal point) move once the model has "
        "this many points")
      .AtLeast(0);
  r.Add("check-calibration", &mapper.self_calibration.check,
        "after mapping, compare each given calibration's focal length with the one the data "
        "prefer (a bundle adjustment of a copy of the model with it free) and warn when they "
        "differ by more than --check-tolerance and by more than 3 standard deviations");
  r.Add("check-tolerance", &mapper.self_calibration.check_tolerance,
        "--check-calibration: the relative focal length difference that warns (0.03: 3 %)")
      .Positive();
  r.Add("refine-rig", &mapper.bundle.refine_rig,
        "adjust the rig's right_from_left in bundle adjustment, with a prior at the calibration");
  r.Add("rig-prior-m", &mapper.bundle.rig_prior_m,
        "prior sigma of the baseline's components, metres (--refine-rig)")
      .Positive();
  r.Add("rig-prior-deg", &mapper.bundle.rig_prior_deg,
        "prior sigma of the rig's rotation, degrees (--refine-rig)")
      .Positive();
  r.Add("iterative-above", &mapper.bundle.iterative_above,
        "frames above which bundle adjustment uses the iterative Schur solver");
  r.Add("ba-threads", &mapper.bundle.threads,
        "Ceres threads of bundle adjustment; with more than one, runs can differ in the last "
        "digits (Ceres then sums in thread order)")
      .AtLeast(1);
  r.Add("seed", &mapper.registration.seed,
        "seed of the PnP RANSAC's sample order (the same seed gives the same model)");
}

}  // namespace benthic
