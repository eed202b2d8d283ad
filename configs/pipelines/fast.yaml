# benthic-run's quick look at a stereo survey: fewer features, nearer neighbours and dense
# matching at a lower width, for checking a dive on deck before the full run.
#   benthic-run --project P --left L --right R --calibration C --config configs/pipelines/fast.yaml
features:
  max-features: 4096
match:
  pairs: sequential
  overlap: 3
sfm:
  mode: stereo
mvs:
  engine: stereo
  match-width: 480
  neighbours: 3
