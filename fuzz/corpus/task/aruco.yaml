targets:
  - name: sign
    detector: aruco
    identity: 3
camera: {fx: 500, fy: 500, cx: 320, cy: 240}
switching: {L: 5}
