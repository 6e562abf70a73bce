# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
import numpy as np
import pytest

import saccade

GONCALVES = {"model": "goncalves"}


def test_the_fovea_maps_and_their_levels(frame):
    pipeline = saccade.FoveaPipeline(GONCALVES)
    maps = pipeline.process(frame, centre=(215.0, 115.0))
    assert maps.S.shape == (64, 16) and maps.S.dtype == np.float32
    assert maps.centre == pytest.approx((215.0, 115.0))
    assert maps.windows[0] == (0, 0, 320, 240)  # level 0: the whole image
    assert maps.windows[-1][2:] == (16, 16)       # the last: unsampled
    assert maps.level(maps.S, 0).shape == (16, 16)
    assert list(maps.pass_times) == ["fovea", "gaussian_derivatives", "disparity", "fovea_saliency"]
    assert not maps.D.any()  # no right image


def test_inputs_change_the_saliency_and_bad_ones_are_named(frame):
    pipeline = saccade.FoveaPipeline(GONCALVES)
    plain = pipeline.process(frame).S
    pipeline.reset()
    visited = np.zeros((16, 16), np.float32)
    assert not np.array_equal(pipeline.process(frame, T=visited).S, plain)
    # With only the scene's features weighted, low-level weights of 0 leave nothing, and 0.5 half.
    features = {"D": 1, "I0": 1, "I1": 1, "I2": 1, "M": 1}
    full = pipeline.process(frame, weights=features).S
    half = pipeline.process(frame, W=np.full((16, 16), 0.5, np.float32), weights=features)
    none = pipeline.process(frame, W=np.zeros((16, 16), np.float32), weights=features)
    assert none.maps["W"].shape == (64, 16) and not none.maps["W"].any()
    assert full.any() and not none.S.any()
    assert half.S == pytest.approx(0.5 * full, abs=1e-6)
    with pytest.raises(saccade.Error, match="fovea input H is 8×8"):
        pipeline.process(frame, H=np.zeros((8, 8), np.float32))
    with pytest.raises(KeyError, match="unknown weight W"):
        pipeline.process(frame, weights={"W": 1})
    with pytest.raises(saccade.Error, match="runs in saccade::Pipeline"):
        saccade.FoveaPipeline(None)


def test_a_stereo_pair_gives_disparity(frame):
    right = np.roll(frame, -4, axis=1)
    maps = saccade.FoveaPipeline(GONCALVES).process(frame, right=right, weights={"D": 3})
    assert maps.D.shape == (64, 16) and maps.D.any()
