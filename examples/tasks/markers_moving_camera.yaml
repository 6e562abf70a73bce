# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# Two ArUco markers to visit, filmed by a hand-held or robot camera that moves, with a third
# marker fixed in the scene as the world frame (print DICT_4X4_50 markers 1, 2 at 10 cm and 0 at
# 20 cm; give your camera's intrinsics):
#   saccade run --input VIDEO --task examples/tasks/markers_moving_camera.yaml --out out
# The targets are tracked in marker 0's frame, so the camera's motion is no motion of theirs, and
# where marker 0 moves in the image the view counts as moved (LS is reset, the FOA comes from S).
targets:
  - {name: first, detector: aruco, identity: 1, marker_length: 0.1}
  - {name: second, detector: aruco, identity: 2, marker_length: 0.1}
camera: {fx: 525, fy: 525, cx: 319.5, cy: 239.5}
world_marker:
  id: 0
  marker_length: 0.2        # the larger, the steadier its pose
  still_pixels: 2
operation_frames: 30
foa:
  map: surprise
  margin: 0.75              # room for the white quiet zone ArUco needs around a marker
tracking:
  orientation_sigma: 0.02   # radians: a single marker's pose noise, larger than a robot's
  position_sigma: 0.02      # metres
