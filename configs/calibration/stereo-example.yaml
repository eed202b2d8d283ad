%YAML:1.0
---
# A stereo calibration as benthic-init reads it (OpenCV FileStorage YAML; XML works too).
# This is the layout cv::FileStorage writes after cv::stereoCalibrate; the values are an
# example (a 1360x1024 machine-vision pair with a 0.12 m baseline), not a real rig.
#
#   K1, K2  3x3 camera matrices, OpenCV's pixel convention (centre of the top-left pixel at 0,0).
#           M1, M2 (OpenCV's stereo sample) are accepted as well. No skew.
#   D1, D2  distortion k1 k2 p1 p2 [k3 [k4 k5 k6]]: 4, 5 or 8 values (12 or 14 when the extra
#           thin-prism / tilt terms are zero). k3..k6 all zero -> COLMAP OPENCV camera, else
#           FULL_OPENCV.
#   R, T    right_from_left: X_right = R * X_left + T (what stereoCalibrate returns).
#           R may also be a Rodrigues 3-vector.
#           T is in the unit given by benthic-init --translation-unit: m (default), cm or mm.
#           stereoCalibrate returns T in the unit of the board's square size you gave it: a
#           board described in millimetres gives T in millimetres -> --translation-unit mm.
#   image_width, image_height (or image_size: [w, h]): the size both cameras' images have.
#
# Keys may be split over several files (--calibration intrinsics.yml --calibration extrinsics.yml).
image_width: 1360
image_height: 1024
K1: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1650.0, 0., 679.5, 0., 1650.0, 511.5, 0., 0., 1. ]
D1: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.12, 0.08, 0., 0., 0. ]
K2: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1652.0, 0., 681.0, 0., 1652.0, 510.0, 0., 0., 1. ]
D2: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ -0.11, 0.07, 0., 0., 0. ]
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -0.12, 0., 0. ]
