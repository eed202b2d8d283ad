# benthic-run's pipeline for a monocular survey (benthic-run --images DIR), or for a stereo
# survey processed as if each image were its own camera: the model's scale is arbitrary, so
# the evaluation fits it.
#   benthic-run --project P --images DIR --calibration C --config configs/pipelines/mono.yaml
colour:
  method: greyworld
match:
  mono: true
  pairs: sequential
  overlap: 10
sfm:
  mode: mono
mvs:
  engine: patchmatch
eval:
  scale: free
