# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
# python3 -m saccade.batch on LocalClusters of 2 worker processes on loopback, against the
# program's own `saccade saliency` on the same inputs.
import logging
import os
import re
import subprocess
import sys
import threading
import time
from pathlib import Path

import cv2
import numpy as np
import pytest
from distributed import Client, LocalCluster

import saccade
from saccade import batch

PROGRAM = os.environ.get("SACCADE_PROGRAM", "")
DATA = Path(os.environ.get("SACCADE_DATA", ""))
IMAGES = [str(DATA / name) for name in ("fruits.jpg", "baboon.jpg", "smarties.png")]


def local_cluster() -> LocalCluster:
    return LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None,
                        silence_logs=logging.ERROR)


@pytest.fixture(scope="module")
def client():
    with local_cluster() as cluster, Client(cluster) as client:
        yield client


def files_of(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def saccade_saliency(arguments: list[str]) -> list[str]:
    """The program's JSON lines for `saccade saliency ARGUMENTS`."""
    done = subprocess.run([PROGRAM, "saliency", *arguments], check=True, capture_output=True, text=True)
    return done.stdout.splitlines()


def write_video(path: Path, frames: int) -> str:
    """A 320 x 240 video of a red square crossing a grey ramp."""
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), 25, (320, 240))
    ramp = np.tile(np.linspace(40, 160, 320, dtype=np.uint8)[None, :, None], (240, 1, 3))
    for i in range(frames):
        frame = ramp.copy()
        x = 10 + (3 * i) % 270
        frame[100:140, x:x + 40] = (30, 30, 230)
        writer.write(frame)
    writer.release()
    return str(path)


@pytest.mark.parametrize("options", [[], ["--flat", "--format", "npy", "--blur", "0.02"]], ids=["folders", "flat"])
def test_a_batch_writes_byte_for_byte_what_saccade_saliency_writes(client, tmp_path, options):
    inputs = [*IMAGES, write_video(tmp_path / "square.avi", 30)]
    expected = saccade_saliency([*inputs, *options, "--out", str(tmp_path / "sequential"), "--quiet"])
    lines = []
    result = batch.run(client, [*inputs, *options, "--out", str(tmp_path / "batch"), "--quiet"], echo=lines.append)
    assert result == batch.BatchResult(inputs=4)
    written = files_of(tmp_path / "batch")
    assert len(written) == (3 + 30 if options else 3 * 5 + 30 * 2)
    assert written == files_of(tmp_path / "sequential")
    assert not (tmp_path / "batch" / batch.STAGING).exists()
    assert len(lines) == 3 + 30
    assert sorted(lines) == sorted(expected)


def test_a_failed_input_is_reported_and_the_others_are_written(client, tmp_path, capsys):
    corrupt = tmp_path / "corrupt.jpg"
    corrupt.write_bytes(b"not a JPEG")
    result = batch.run(client, [IMAGES[0], str(corrupt), IMAGES[1], "--out", str(tmp_path / "batch"), "--quiet"],
                       echo=lambda line: None)
    assert result.inputs == 3
    assert list(result.failed) == [str(corrupt)]
    assert "not an image that OpenCV can decode" in result.failed[str(corrupt)]
    assert f"{str(corrupt)}: not an image" in capsys.readouterr().err
    saccade_saliency([IMAGES[0], IMAGES[1], "--out", str(tmp_path / "sequential"), "--quiet"])
    assert files_of(tmp_path / "batch") == files_of(tmp_path / "sequential")


def test_a_worker_killed_mid_task_loses_nothing_and_writes_each_file_once(tmp_path):
    video = write_video(tmp_path / "long.avi", 600)
    inputs = [video, *IMAGES]
    out = tmp_path / "batch"
    lines, outcome = [], {}
    with local_cluster() as cluster, Client(cluster) as client:
        run = threading.Thread(target=lambda: outcome.update(
            result=batch.run(client, [*inputs, "--out", str(out), "--quiet"], echo=lines.append)))
        run.start()
        # The video's task names its staging folder after its worker's process: kill that process
        # once the task has written some of its frames, and none has reached DIR.
        deadline = time.monotonic() + 60
        while True:
            assert time.monotonic() < deadline, "the video's task never started writing"
            frames = list((out / batch.STAGING).glob("long-*/long/frame_*"))
            if len(frames) >= 20:
                break
            time.sleep(0.002)
        assert not (out / "long").exists()
        pid = int(re.match(r"long-(\d+)-", frames[0].parent.parent.name).group(1))
        os.kill(pid, 9)
        run.join(timeout=120)
        assert not run.is_alive()
        assert pid not in client.run(os.getpid).values()
    assert outcome["result"] == batch.BatchResult(inputs=4)
    expected = saccade_saliency([*inputs, "--out", str(tmp_path / "sequential"), "--quiet"])
    assert files_of(out) == files_of(tmp_path / "sequential")
    assert not (out / batch.STAGING).exists()
    assert sorted(lines) == sorted(expected)  # the killed attempt's lines are not among them
    assert len(lines) == 600 + 3


def run_module(*arguments: str, cwd=None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "saccade.batch", *arguments], capture_output=True, text=True, cwd=cwd,
                          timeout=300)


def test_the_module_runs_a_local_cluster_and_exits_2_when_an_input_fails(tmp_path):
    corrupt = tmp_path / "corrupt.png"
    corrupt.write_bytes(b"")
    done = run_module(IMAGES[2], str(corrupt), "--out", str(tmp_path / "batch"), "--workers", "2", "--flat", "--quiet")
    assert done.returncode == 2, done.stderr
    assert "1 of 2 inputs failed" in done.stderr and str(corrupt) in done.stderr
    assert [json_line.startswith('{"input":') for json_line in done.stdout.splitlines()] == [True]
    assert set(files_of(tmp_path / "batch")) == {"smarties.tiff"}


@pytest.mark.parametrize("arguments, message", [
    (["--out", "x"], "INPUT is required"),
    (["camera:0", "--out", "x"], "a camera has no end"),
    ([IMAGES[0], "--out", "x", "--workers", "0"], "0 is not a number of workers"),
    ([IMAGES[0], "--out", "x", "--workers", "2", "--scheduler", "tcp://127.0.0.1:1"], "not allowed with argument"),
    ([IMAGES[0], "--out", "x", "--size", "huge"], "--size"),
    ([IMAGES[0], IMAGES[0].replace(".jpg", ".png"), "--out", "x"], "whose files it would overwrite"),
])
def test_wrong_arguments_are_refused_before_a_cluster_starts(tmp_path, arguments, message):
    done = run_module(*arguments, cwd=tmp_path)
    assert done.returncode == 2
    assert message in done.stderr
    assert "Traceback" not in done.stderr


def test_run_refuses_wrong_arguments_with_saccades_error(client, tmp_path):
    with pytest.raises(saccade.Error, match="--fixations"):
        batch.run(client, [IMAGES[0], "--out", str(tmp_path), "--fixations", "-1"])
