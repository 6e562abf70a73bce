# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
"""saccade: Itti-Koch saliency, Bayesian surprise and Goncalves' fovea on numpy arrays.

Frames are numpy arrays: H x W (grey), H x W x 3 (BGR, as OpenCV reads them) or H x W x 4 (BGRA),
of dtype uint8 or uint16. A C-contiguous frame is read in place; any other is copied first. Other
dtypes are refused with a TypeError. The maps that come back are float32 copies, yours to keep:
the pipeline reuses its own buffers for the next frame. Errors of the library are saccade.Error
(a RuntimeError) with its message; a lost Vulkan device is saccade.DeviceLost. The GIL is
released while a frame is processed, so pipelines in several threads run side by side.
"""
from __future__ import annotations

import json
import os
from typing import Any, Mapping, Optional, Union

import numpy as np

from . import _saccade
from ._saccade import DeviceLost, Error, devices, git_commit, version

__all__ = ["Pipeline", "Maps", "FoveaPipeline", "FoveaMaps", "Controller", "saliency", "selftest", "devices", "version", "git_commit",
           "Error", "DeviceLost"]

ConfigSource = Union[None, Mapping[str, Any], str, os.PathLike]


class Maps:
    """One frame of the Itti model: saliency S and surprise LS (bits) at the map level, the
    conspicuity maps by feature ("intensity", "color", "orientation"), and, with keep_features,
    the 54 feature maps. All float32 arrays, copies."""

    def __init__(self, maps: dict, ior_radius: float):
        self.saliency: np.ndarray = maps["saliency"]
        self.surprise: np.ndarray = maps["surprise"]
        self.conspicuity: dict[str, np.ndarray] = maps["conspicuity"]
        self.features: list[dict] = maps["features"]
        self.input_size: tuple[int, int] = maps["input_size"]  # (width, height) of the frame
        self.map_level: int = maps["map_level"]
        self.frame_index: int = maps["frame_index"]
        self.pass_times: dict[str, float] = maps["pass_times"]  # milliseconds per pass
        self._ior_radius = ior_radius

    def fixations(self, count: int = 5) -> list[tuple[float, float, float]]:
        """The `count` most salient places in the order attention visits them (winner-take-all with
        inhibition of return), as (x, y, value) with x, y in input pixels."""
        return _saccade.attend(self.saliency, self.input_size, self.map_level, count, self._ior_radius)

    def to_input_size(self, map: Optional[np.ndarray] = None) -> np.ndarray:
        """A map of this frame (default: the saliency map) at the frame's size, each map pixel
        where it lies (saccade::to_input_size)."""
        return _saccade.to_input_size(self.saliency if map is None else map, self.input_size, self.map_level)


class _Stream:
    """What both pipelines share: the backend that runs and why, and forgetting the past frames."""

    def reset(self) -> None:
        """Forget the frames before: the next one is a first frame (Itti: LS = 0; goncalves: no
        frame difference)."""
        self._pipeline.reset()

    @property
    def backend(self) -> str:
        """The backend that runs: "cpu" or "vulkan"."""
        return self._pipeline.backend

    @property
    def notice(self) -> str:
        """Why "auto" runs on the CPU (no usable device, or the device was lost), in one line;
        empty when it does not."""
        return self._pipeline.notice


class Pipeline(_Stream):
    """The Itti model for one camera stream, with the surprise beliefs kept from frame to frame.

    config: None (the defaults), a dict with the keys of docs/configuration.md, or the path of a
    YAML file. backend: "cpu", "vulkan" or "auto" (Vulkan where a device works, else the CPU, with
    the reason in `notice`). device: a Vulkan device index of devices(), -1 for the default."""

    def __init__(self, config: ConfigSource = None, backend: str = "cpu", device: int = -1,
                 keep_features: bool = False):
        self._pipeline = _saccade.Pipeline(config, backend, device, keep_features)

    def process(self, image: np.ndarray) -> Maps:
        """The maps of the next frame of the stream."""
        return Maps(self._pipeline.process(image), self._pipeline.ior_radius)


class FoveaMaps:
    """One frame of the goncalves model: the fovea's maps, each (levels * size) x size float32
    (level k is rows k*size to (k+1)*size), copies. S is the task-weighted saliency."""

    def __init__(self, maps: dict):
        self.maps: dict[str, np.ndarray] = {k: maps[k] for k in ("S", "F", "difference", "I0", "I1", "I2", "M", "D",
                                                                 "P", "T", "E", "H", "W")}
        self.S: np.ndarray = maps["S"]
        self.D: np.ndarray = maps["D"]
        self.windows: list[tuple[int, int, int, int]] = maps["windows"]  # per level: x, y, width, height
        self.centre: tuple[float, float] = maps["centre"]
        self.size: int = maps["size"]
        self.input_size: tuple[int, int] = maps["input_size"]
        self.frame_index: int = maps["frame_index"]
        self.pass_times: dict[str, float] = maps["pass_times"]

    def level(self, map: np.ndarray, k: int) -> np.ndarray:
        """Level k of a fovea map: size x size cells."""
        return map[k * self.size:(k + 1) * self.size]


class FoveaPipeline(_Stream):
    """Goncalves' model for one camera stream (a configuration with model: goncalves)."""

    def __init__(self, config: ConfigSource, backend: str = "cpu", device: int = -1):
        self._pipeline = _saccade.FoveaPipeline(config, backend, device)

    def process(self, image: np.ndarray, *, centre: Optional[tuple[float, float]] = None,
                T: Optional[np.ndarray] = None, E: Optional[np.ndarray] = None, H: Optional[np.ndarray] = None,
                W: Optional[np.ndarray] = None, weights: Optional[Mapping[str, float]] = None,
                right: Optional[np.ndarray] = None) -> FoveaMaps:
        """The fovea's maps of the next frame: its centre in input pixels (default the image
        centre), the region maps T, E, H and the low-level weights W (size x size float32 in
        [0, 1]), the weights (D, I0, I1, I2, M, E, P, T, H) and the right image of a stereo pair."""
        return FoveaMaps(self._pipeline.process(image, centre=centre, T=T, E=E, H=H, W=W,
                                                weights=None if weights is None else dict(weights), right=right))


class Controller:
    """The attention controller of the main paper for a task file (docs/host.md): per frame it picks
    the focus of attention, looks for the task's current target there, tracks it and switches
    between bottom-up and top-down attention, on its own Itti pipeline."""

    def __init__(self, task: Union[str, os.PathLike], config: ConfigSource = None, backend: str = "cpu"):
        self._controller = _saccade.Controller(os.fspath(task), config, backend)

    def step(self, image: np.ndarray, *, view_moved: bool = False, operation_done: bool = False) -> dict:
        """The decision for the next frame as `saccade run` writes it to timeline.jsonl: frame,
        mode, state, foa {x, y, w, h} or None, target, detections, uncertainty_bits, estimate,
        view_moved, transitions, ms. view_moved: the camera moved since the last frame;
        operation_done: the operation on the current target is finished (TD_o)."""
        return json.loads(self._controller.step(image, view_moved=view_moved, operation_done=operation_done))

    @property
    def notice(self) -> str:
        return self._controller.notice


def saliency(image: np.ndarray, size: str = "input", config: ConfigSource = None, backend: str = "cpu") -> np.ndarray:
    """The saliency map of one image, in the manner of cv2.saliency: at the image's size
    (size="input") or at the map level (size="map"), float32."""
    if size not in ("input", "map"):
        raise ValueError(f"size: 'input' or 'map' expected, got {size!r}")
    maps = Pipeline(config, backend).process(image)
    return maps.to_input_size() if size == "input" else maps.saliency


def selftest(device: int = -1, tolerance_scale: float = 1.0) -> dict:
    """Every pass of both models on synthetic frames, on the Vulkan device (an index of devices(),
    -1 for the default) against the CPU reference: the report `saccade selftest --json` writes,
    {"saccade", "device", "tolerance_scale", "passed", "validation_messages", "results": [{"model",
    "case", "size", "pass", "difference", "tolerance", "passed", "outputs", "worst"}, ...]}.
    Raises saccade.Error when no Vulkan device is usable."""
    return json.loads(_saccade.selftest(device, tolerance_scale))
