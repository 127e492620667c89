# The pool scenario's rig (host/sim/scene.cpp, `dualeye render --scenario pool`'s calib.yml) as ROS's
# camera_calibration writes a stereo pair: metres, 5 decimals. tests/test_ros_camera_info.cpp reads it.
image_width: 640
image_height: 480
camera_name: dualeye_pool/right
camera_matrix:
  rows: 3
  cols: 3
  data: [702.00000, 0.00000, 321.00000, 0.00000, 702.00000, 238.50000, 0.00000, 0.00000, 1.00000]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.11000, 0.05000, 0.00050, -0.00030, 0.00000]
rectification_matrix:
  rows: 3
  cols: 3
  data: [0.99997, -0.00333, -0.00667, 0.00333, 0.99999, -0.00002, 0.00667, -0.00000, 0.99998]
projection_matrix:
  rows: 3
  cols: 4
  data: [696.45752, 0.00000, 322.09079, -104.47153, 0.00000, 696.45752, 239.20450, 0.00000, 0.00000, 0.00000, 1.00000, 0.00000]
