targets:
  - name: x
    detector: yolo
