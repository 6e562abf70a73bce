# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# The package's tests run against a build: PYTHONPATH=BUILD/python (ctest's PythonPackage sets it,
# and SACCADE_PROGRAM to the build's `saccade`).
import numpy as np
import pytest


@pytest.fixture
def frame() -> np.ndarray:
    """A 240 x 320 BGR frame of random texture with a bright square, the same every time."""
    image = (np.random.default_rng(7).random((240, 320, 3)) * 120).astype(np.uint8)
    image[100:130, 200:230] = 255
    return image
