# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
targets:
  - {name: sign, detector: aruco, identity: 1, marker_length: 0.2}
camera: {fx: 525, fy: 525, cx: 319.5, cy: 239.5}
world_marker: {id: 0, dictionary: DICT_4X4_50, marker_length: 0.4, still_pixels: 2}
