# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# The package's tests run against a build: PYTHONPATH=BUILD/python, SACCADE_PROGRAM (the build's
# `saccade`) and SACCADE_DATA (the sample data), which ctest's PythonPackage sets.
import os

import numpy as np
import pytest


def pytest_configure(config):
    missing = [name for name in ("SACCADE_PROGRAM", "SACCADE_DATA") if name not in os.environ]
    if missing:
        raise pytest.UsageError(f"set {' and '.join(missing)}, or run the suite through ctest: "
                                "ctest --test-dir build -R PythonPackage")


@pytest.fixture
def frame() -> np.ndarray:
    """A 240 x 320 BGR frame of random texture with a bright square, the same every time."""
    image = (np.random.default_rng(7).random((240, 320, 3)) * 120).astype(np.uint8)
    image[100:130, 200:230] = 255
    return image
