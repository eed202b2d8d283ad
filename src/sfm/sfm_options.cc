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
        "adjust focal lengths and distortion in bundle adjustment, with a prior at the "
        "calibration");
  r.Add("focal-prior", &mapper.bundle.focal_prior,
        "prior sigma of a focal length, as a fraction of it (--refine-intrinsics)")
      .Positive();
  r.Add("distortion-prior", &mapper.bundle.distortion_prior,
        "prior sigma of a distortion coefficient (--refine-intrinsics)")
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
