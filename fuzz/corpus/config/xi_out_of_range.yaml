surprise:
  xi: 2
