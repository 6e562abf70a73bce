#!/usr/bin/python3
# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
"""Where people would look in an image: its saliency map as a heat map over it, with the first
fixations numbered.

    PYTHONPATH=build/python examples/python/heatmap.py IMAGE [OUT.png] [--fixations N] [--backend cpu|vulkan|auto]
"""
import argparse
import sys

import cv2
import numpy as np

import saccade


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("image")
    parser.add_argument("out", nargs="?", default="heatmap.png")
    parser.add_argument("--fixations", type=int, default=3)
    parser.add_argument("--backend", default="cpu", choices=["cpu", "vulkan", "auto"])
    args = parser.parse_args()
    image = cv2.imread(args.image, cv2.IMREAD_COLOR)
    if image is None:
        print(f"heatmap: {args.image}: not an image OpenCV can read", file=sys.stderr)
        return 2
    try:
        pipeline = saccade.Pipeline(backend=args.backend)
        maps = pipeline.process(image)
    except saccade.Error as error:
        print(f"heatmap: {args.image}: {error}", file=sys.stderr)
        return 2
    at_input = maps.to_input_size()
    peak = float(at_input.max())
    scaled = np.uint8(np.clip(at_input / peak, 0, 1) * 255) if peak > 0 else np.zeros(at_input.shape, np.uint8)
    picture = cv2.addWeighted(image, 0.5, cv2.applyColorMap(scaled, cv2.COLORMAP_JET), 0.5, 0)
    for n, (x, y, _) in enumerate(maps.fixations(args.fixations), start=1):
        cv2.circle(picture, (round(x), round(y)), 12, (255, 255, 255), 2)
        cv2.putText(picture, str(n), (round(x) + 14, round(y) + 6), cv2.FONT_HERSHEY_SIMPLEX, 0.7, (255, 255, 255), 2)
    if not cv2.imwrite(args.out, picture):
        print(f"heatmap: cannot write {args.out}", file=sys.stderr)
        return 2
    print(f"{args.out}: the saliency of {args.image} on the {pipeline.backend} backend")
    return 0


if __name__ == "__main__":
    sys.exit(main())
