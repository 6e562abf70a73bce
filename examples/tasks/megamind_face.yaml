# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# The face in Megamind.avi (scripts/setup copies it to .cache/data):
#   saccade run --input .cache/data/Megamind.avi --task examples/tasks/megamind_face.yaml --out out
targets:
  - name: face
    detector: cascade
    cascade: /usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml
operation_frames: 30    # plain video: an operation counts as done after 30 frames in TD_o
switching:
  L: 10                 # frames a lost face is still looked for where it was
  uncertainty_threshold: 0.12
foa:
  map: surprise
  margin: 0.5           # room around a salient blob for the cascade's window
