# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
import json
import os
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest

import saccade


def write_ppm(path: Path, bgr: np.ndarray) -> None:
    """A binary PPM, which OpenCV reads as the same BGR pixels."""
    height, width, _ = bgr.shape
    path.write_bytes(b"P6\n%d %d\n255\n" % (width, height) + np.ascontiguousarray(bgr[:, :, ::-1]).tobytes())


def test_the_maps_equal_the_cpp_library_s(frame, tmp_path):
    """The same frame through the program (`saccade saliency --format npy`) and through Python."""
    write_ppm(tmp_path / "frame.ppm", frame)
    subprocess.run([os.environ["SACCADE_PROGRAM"], "saliency", str(tmp_path / "frame.ppm"), "--format", "npy", "--size", "map",
                    "--out", str(tmp_path / "out")], check=True, capture_output=True)
    maps = saccade.Pipeline().process(frame)
    assert maps.saliency.dtype == np.float32 and maps.saliency.shape == (30, 40)  # level 3 for 320 × 240
    assert np.array_equal(maps.saliency, np.load(tmp_path / "out" / "frame" / "saliency.npy"))
    for feature in ("intensity", "color", "orientation"):
        assert np.array_equal(maps.conspicuity[feature], np.load(tmp_path / "out" / "frame" / f"conspicuity_{feature}.npy"))
    assert maps.saliency.max() > 0


def test_fixations_are_in_input_pixels_and_find_the_bright_square(frame):
    maps = saccade.Pipeline().process(frame)
    fixations = maps.fixations(3)
    assert len(fixations) == 3
    x, y, value = fixations[0]
    assert 190 <= x <= 240 and 90 <= y <= 140, fixations
    assert value == pytest.approx(float(maps.saliency.max()))
    assert [f[2] for f in fixations] == sorted((f[2] for f in fixations), reverse=True)


def test_saliency_of_one_image_at_either_size(frame):
    at_input = saccade.saliency(frame)
    assert at_input.shape == frame.shape[:2] and at_input.dtype == np.float32
    assert np.array_equal(saccade.saliency(frame, size="map"), saccade.Pipeline().process(frame).saliency)
    with pytest.raises(ValueError, match="'input' or 'map'"):
        saccade.saliency(frame, size="half")


def test_surprise_starts_at_zero_and_reset_starts_again(frame):
    pipeline = saccade.Pipeline()
    first = pipeline.process(frame)
    assert first.frame_index == 0 and not first.surprise.any()
    assert pipeline.process(frame).surprise.any()
    pipeline.reset()
    assert pipeline.process(frame).frame_index == 0


def test_maps_are_copies_the_next_frame_leaves_alone(frame):
    pipeline = saccade.Pipeline()
    first = pipeline.process(frame)
    kept = first.saliency.copy()
    pipeline.process(np.ascontiguousarray(frame[::-1]))
    assert np.array_equal(first.saliency, kept)


def test_a_config_from_a_dict_or_a_file(frame, tmp_path):
    weighted = saccade.Pipeline({"weights": {"intensity": 1, "color": 0, "orientation": 0}}).process(frame)
    assert not np.array_equal(weighted.saliency, saccade.Pipeline().process(frame).saliency)
    (tmp_path / "attention.yaml").write_text("weights:\n  intensity: 1\n  color: 0\n  orientation: 0\n")
    from_file = saccade.Pipeline(tmp_path / "attention.yaml").process(frame)
    assert np.array_equal(from_file.saliency, weighted.saliency)


def test_features_on_request(frame):
    maps = saccade.Pipeline(keep_features=True).process(frame)
    assert len(maps.features) == 54
    assert {f["name"] for f in maps.features} >= {"I", "RG+", "BY-", "O45"}


def test_library_errors_are_saccade_errors_with_its_message(frame, tmp_path):
    pipeline = saccade.Pipeline()
    with pytest.raises(saccade.Error, match="smaller than the 64 pixels"):
        pipeline.process(np.zeros((10, 10, 3), np.uint8))
    with pytest.raises(saccade.Error, match="unknown key surprise.ksi"):
        saccade.Pipeline({"surprise": {"ksi": 0.5}})
    with pytest.raises(saccade.Error, match="out of range"):
        saccade.Pipeline({"normalize": {"ceiling": -1}})
    with pytest.raises(saccade.Error, match="missing.yaml"):
        saccade.Pipeline(tmp_path / "missing.yaml")
    with pytest.raises(saccade.Error, match="unknown backend 'gpu'"):
        saccade.Pipeline(backend="gpu")
    with pytest.raises(saccade.Error, match="runs in saccade::FoveaPipeline"):
        saccade.Pipeline({"model": "goncalves"})
    assert issubclass(saccade.Error, RuntimeError) and issubclass(saccade.DeviceLost, saccade.Error)
    with pytest.raises(TypeError, match="None, a dict or a path"):
        saccade.Pipeline(3)


def test_arrays_of_another_layout_are_converted_and_of_another_type_refused(frame):
    pipeline = saccade.Pipeline()
    mirrored = frame[:, ::-1]  # a view with a negative stride
    assert not mirrored.flags["C_CONTIGUOUS"]
    expected = saccade.Pipeline().process(np.ascontiguousarray(mirrored)).saliency
    assert np.array_equal(pipeline.process(mirrored).saliency, expected)
    pipeline.reset()
    grey = np.ascontiguousarray(frame[:, :, 1])
    assert pipeline.process(grey).saliency.shape == expected.shape
    assert pipeline.process(frame.astype(np.uint16) * 257).saliency.shape == expected.shape
    for wrong in (frame.astype(np.float64), frame.astype(bool), frame.astype(np.int8)):
        with pytest.raises(TypeError, match="uint8 or uint16"):
            pipeline.process(wrong)
    for shape in ((240, 320, 2), (240, 320, 3, 1), (240,)):
        with pytest.raises(ValueError, match="H×W"):
            pipeline.process(np.zeros(shape, np.uint8))


def test_two_threads_with_a_pipeline_each(frame):
    frames = [frame, np.ascontiguousarray(frame[::-1, ::-1])]
    expected = [saccade.Pipeline().process(f).saliency for f in frames]
    results = [None, None]

    def run(i):
        pipeline = saccade.Pipeline()
        for _ in range(5):
            results[i] = pipeline.process(frames[i]).saliency
            pipeline.reset()

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert all(np.array_equal(results[i], expected[i]) for i in range(2))


def test_versions_and_devices():
    assert saccade.version().count(".") == 2
    assert saccade.git_commit()
    try:
        devices = saccade.devices()
    except saccade.Error as error:  # no Vulkan loader or instance on this machine
        assert "Vulkan" in str(error)
        return
    assert all({"index", "name", "type", "chosen_by_default"} <= set(d) for d in devices)


def test_the_heat_map_example(tmp_path):
    """examples/python/heatmap.py on a sample image writes a picture of the image's size."""
    import cv2

    example = Path(__file__).resolve().parents[2] / "examples" / "python" / "heatmap.py"
    image = Path(os.environ["SACCADE_DATA"]) / "fruits.jpg"
    out = tmp_path / "heatmap.png"
    subprocess.run([sys.executable, str(example), str(image), str(out)], check=True, capture_output=True)
    picture = cv2.imread(str(out))
    assert picture is not None and picture.shape == cv2.imread(str(image)).shape
    failed = subprocess.run([sys.executable, str(example), str(tmp_path / "none.jpg")], capture_output=True, text=True)
    assert failed.returncode == 2 and "not an image" in failed.stderr


def test_the_controller_decides_as_saccade_run_does(tmp_path):
    """The task file's controller on the first frames of vtest.avi: each decision is the line
    `saccade run` writes to timeline.jsonl for that frame, but for the stages' times (and the
    program's decoding, which the caller does here)."""
    import cv2

    root = Path(__file__).resolve().parents[2]
    video, task = Path(os.environ["SACCADE_DATA"]) / "vtest.avi", root / "examples" / "tasks" / "vtest_people.yaml"
    frames = 12  # fewer than the task's operation_frames: saccade run declares no operation done
    subprocess.run([os.environ["SACCADE_PROGRAM"], "run", "--input", str(video), "--task", str(task), "--out", str(tmp_path),
                    "--max-frames", str(frames), "--quiet"], check=True, capture_output=True)
    expected = [json.loads(line) for line in (tmp_path / "timeline.jsonl").read_text().splitlines()]
    controller = saccade.Controller(task)
    capture = cv2.VideoCapture(str(video))
    decisions = []
    for _ in range(frames):
        ok, image = capture.read()
        assert ok
        decisions.append(controller.step(image))
    for decision, line in zip(decisions, expected, strict=True):
        assert set(decision["ms"]) == set(line["ms"]) - {"decode"}
        decision.pop("ms"), line.pop("ms")
        assert decision == line
    assert decisions[0]["state"] == "BU_s" and any(d["detections"] for d in decisions)
    with pytest.raises(saccade.Error, match="missing.yaml"):
        saccade.Controller(tmp_path / "missing.yaml")


def test_selftest_gives_the_programs_report(tmp_path):
    """saccade.selftest() and `saccade selftest --json` on the same device: the same rows."""
    try:
        report = saccade.selftest()
    except saccade.Error as error:  # no usable Vulkan device here: the program says so too
        assert subprocess.run([os.environ["SACCADE_PROGRAM"], "selftest"], capture_output=True).returncode == 2
        pytest.skip(f"no Vulkan device: {error}")
    subprocess.run([os.environ["SACCADE_PROGRAM"], "selftest", "--json", str(tmp_path / "selftest.json")], check=True,
                   capture_output=True)
    program = json.loads((tmp_path / "selftest.json").read_text())
    assert report["passed"] and program["passed"]
    assert report["device"] == program["device"]
    rows = lambda r: [(x["model"], x["case"], x["size"], x["pass"], x["passed"]) for x in r["results"]]
    assert rows(report) == rows(program) and len(rows(report)) > 40
    assert {"fovea_saliency", "surprise", "normalize"} <= {x["pass"] for x in report["results"]}
