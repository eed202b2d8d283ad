# benthic-run's pipeline for a calibrated stereo survey (the default): every section holds one
# stage's options under their long names (benthic-<stage> --help lists them). A stage without a
# section runs with its defaults.
#   benthic-run --project P --left L --right R --calibration C --config configs/pipelines/stereo.yaml
colour:
  method: greyworld
match:
  # a survey is a sequence: each frame is matched with the next ones
  pairs: sequential
  overlap: 5
sfm:
  mode: stereo
mvs:
  engine: stereo
