# The tank study (docs/study.md): benthic-synth's replica seabed (1.22 x 2.14 m, three rocks)
# surveyed with both rigs of configs/synth/rigs.md, every system on every survey, each final
# mesh aligned to the ground-truth mesh and its distances summarised as the study did.
#   benthic-run study configs/studies/tank.yaml [--scale 0.5] [--frames N] [--out DIR]
# Paths are relative to this file; `out` is relative to the folder the study is run from.
out: study-tank
scale: 1      # benthic-synth's --scale for every synthetic survey (0.5: within the hour)
frames: 0     # stereo pairs per survey; 0: benthic-synth's default (80 x scale, at most 80)
# Two 0.6 m scale bars lie on the board in every survey (benthic-synth --scale-bars), as survey
# teams lay them; only the "scale bars" systems use them.
surveys:
  - name: low-cost
    synth: {scene: tank, rig: lowcost, water: pure, seed: 7, scale-bars: 2}
  - name: high-end
    synth: {scene: tank, rig: highend, water: pure, seed: 7, scale-bars: 2}
systems:
  - name: stereo
    pipeline: ../pipelines/stereo.yaml
  - name: mono
    pipeline: ../pipelines/mono.yaml
    images: left          # the left camera alone: the scale is fitted (free)
  # The low-cost rig's calibration.yaml has a baseline 1 % long, as a real calibration might;
  # this row runs that rig with its true calibration (the high-end rig's is already true).
  - name: stereo, true calibration
    pipeline: ../pipelines/stereo.yaml
    calibration: true
  # The given calibration, with the bars' known length setting the model's scale
  # (benthic-sfm --scale-bars): the baseline's 1 % no longer sets it.
  - name: stereo, scale bars
    pipeline: ../pipelines/stereo.yaml
    scale-bars: true
  - name: COLMAP mono     # COLMAP's features, matches and mapper, then benthic's dense stages
    peer: colmap
    pipeline: ../pipelines/mono.yaml
  - name: OpenMVS         # on the COLMAP row's workspace; runs when BENTHIC_PEERS holds it
    peer: openmvs
evaluation:
  until: mesh             # the product measured: mesh (mesh/mesh.ply) or texture
  crop: gt-bbox
  clip: 0.12              # metres: the top of every figure's colour scale
  bins: 60
  thresholds: 5,10,20     # millimetres: the F-score thresholds
