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
  # the rig's right_from_left adjusted in bundle adjustment with a prior at the calibration:
  # a real calibration is a little off (the low-cost rig's principal points by 2 px, which bias
  # every stereo depth by 6-10 %), and the model's rig is what benthic-mvs triangulates with.
  # benchmarks/sfm/RESULTS.md: low-cost given calibration 18.7 -> 4.4 mm after a similarity fit,
  # high-end transect 1.29 -> 1.17 mm.
  refine-rig: true
mvs:
  engine: stereo
