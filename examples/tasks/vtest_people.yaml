# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# Walking people in vtest.avi (scripts/setup copies it to .cache/data):
#   saccade run --input .cache/data/vtest.avi --task examples/tasks/vtest_people.yaml --out out
targets:
  - name: person
    detector: cascade
    cascade: /usr/share/opencv4/haarcascades/haarcascade_fullbody.xml
    min_size: 32
operation_frames: 20
foa:
  map: surprise             # motion makes them surprising
  margin: 0.6
  max_side: 240
