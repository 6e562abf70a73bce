# SPDX-FileCopyrightText: 2026 The saccade authors
# SPDX-License-Identifier: Apache-2.0
"""`saccade saliency` on a Dask cluster, one task per image or video:

    python3 -m saccade.batch INPUT... --out DIR [saccade saliency's options]
                             [--workers N | --scheduler ADDRESS]

The arguments other than --workers and --scheduler are `saccade saliency`'s, read by the
program's own option table, and each task runs the program's own code: the files are byte for
byte those `saccade saliency` writes on one machine, and each image's or frame's JSON line is
printed on stdout as its input is done (inputs in the order they finish).

Each worker thread makes its pipeline once, for its first task. A task writes into a folder of its
own under DIR/.saccade-batch/ and moves each file into DIR by a rename when its input is done, so
that a file in DIR is always whole: a worker that dies mid-task leaves nothing there, and Dask
retries its tasks on the workers left. An input that fails is reported on stderr and the others go
on; the exit status is then 2. With --scheduler, every worker must import this package and see the
inputs and DIR at the same paths (a shared file system).
"""
from __future__ import annotations

import argparse
import logging
import os
import shutil
import sys
import tempfile
import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional, Sequence

from . import _saccade
from ._saccade import DeviceLost, Error

__all__ = ["BatchResult", "run", "main"]

PROGRAM = "python3 -m saccade.batch"
STAGING = ".saccade-batch"  # under DIR: the tasks' unfinished files

_local = threading.local()  # a worker thread's runs, by their arguments


def _worker(arguments: tuple[str, ...]) -> _saccade.SaliencyWorker:
    runs = _local.__dict__.setdefault("runs", {})
    if arguments not in runs:
        runs[arguments] = _saccade.SaliencyWorker(list(arguments))
    return runs[arguments]


def _move_into(folder: Path, out: Path) -> None:
    """Moves every file under folder to the same place under out, each by one rename."""
    for path in sorted(folder.rglob("*")):
        if path.is_dir():
            continue
        target = out / path.relative_to(folder)
        target.parent.mkdir(parents=True, exist_ok=True)
        os.replace(path, target)


def _process(arguments: tuple[str, ...], input: str, right: str, out: str) -> list[str]:
    """One task: the input's maps written into DIR, its JSON lines returned."""
    staging = Path(out) / STAGING
    staging.mkdir(parents=True, exist_ok=True)
    # Named after the worker's process too, which says whose a folder left behind by a dead one was.
    folder = Path(tempfile.mkdtemp(prefix=f"{Path(input).stem[:40]}-{os.getpid()}-", dir=staging))
    try:
        try:
            lines = _worker(arguments).process(input, right, str(folder))
        except DeviceLost:
            _local.runs.pop(arguments, None)  # the next task makes a new pipeline, on the CPU if it must
            raise
        _move_into(folder, Path(out))
        return lines
    finally:
        shutil.rmtree(folder, ignore_errors=True)


@dataclass
class BatchResult:
    inputs: int
    failed: dict[str, str] = field(default_factory=dict)  # input → its error's message


def _one_line(message: str) -> str:
    return " ".join(message.split())


def run(client, arguments: Sequence[str], *, echo: Callable[[str], None] = print,
        progress: Optional[bool] = None) -> BatchResult:
    """Runs `saccade saliency ARGUMENTS` on the cluster of a distributed.Client, one task per input.

    echo receives each JSON line; progress: a progress bar on stderr (None: on a terminal, unless
    --quiet). Raises saccade.Error when the arguments are wrong, before any task starts."""
    from distributed import as_completed
    from tqdm import tqdm

    arguments = tuple(arguments)
    plan = _saccade.saliency_plan(list(arguments))
    rights = plan["rights"] or [""] * len(plan["inputs"])
    futures = {client.submit(_process, arguments, input, right, plan["out"], pure=False): input
               for input, right in zip(plan["inputs"], rights)}
    result = BatchResult(inputs=len(futures))
    with tqdm(total=len(futures), unit="input", file=sys.stderr, disable=True if plan["quiet"] else progress) as bar:
        for future in as_completed(futures):
            input = futures[future]
            if future.status == "finished":
                for line in future.result():
                    echo(line)
            else:
                # saccade's errors name the input; Dask's (KilledWorker, a cancelled task) do not
                message = _one_line(str(future.exception())) if future.status == "error" else "the task was cancelled"
                result.failed[input] = message if message.startswith(input) else f"{input}: {message}"
                bar.write(f"{PROGRAM}: {result.failed[input]}", file=sys.stderr)
            bar.update()
    shutil.rmtree(Path(plan["out"]) / STAGING, ignore_errors=True)
    return result


def _positive(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"{value} is not a number of workers (N >= 1)")
    return value


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog=PROGRAM, allow_abbrev=False, formatter_class=argparse.RawDescriptionHelpFormatter,
        usage="%(prog)s INPUT... --out DIR [saccade saliency's options] [--workers N | --scheduler ADDRESS]",
        description="saccade saliency on a Dask cluster, one task per image or video: the same files, each moved "
                    "into DIR whole when its input is done; a dead worker's tasks are retried, a failed input "
                    "is reported and the others go on (exit status 2).",
        epilog="The options of saccade saliency, taken as they are (saccade saliency --help says what it writes):\n\n"
               + _saccade.saliency_help())
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--workers", type=_positive, metavar="N",
                       help="a LocalCluster of N worker processes on this machine, one thread each "
                            "(default: one per core)")
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="the Dask cluster whose scheduler is at ADDRESS (for example tcp://host:8786)")
    return parser


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = _parser()
    ours, arguments = parser.parse_known_args(argv)
    try:
        _saccade.saliency_plan(arguments)  # wrong arguments fail here, before a cluster starts
    except Error as error:
        parser.exit(2, f"{parser.prog}: error: {_one_line(str(error))}\n")

    from distributed import Client, LocalCluster

    def echo(line: str) -> None:
        print(line, flush=True)

    if ours.scheduler:
        with Client(ours.scheduler) as client:
            result = run(client, arguments, echo=echo)
    else:
        with LocalCluster(n_workers=ours.workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                          host="127.0.0.1", dashboard_address=None, silence_logs=logging.ERROR) as cluster, \
                Client(cluster) as client:
            result = run(client, arguments, echo=echo)
    if not result.failed:
        return 0
    names = ", ".join(list(result.failed)[:5]) + (", …" if len(result.failed) > 5 else "")
    print(f"{parser.prog}: {len(result.failed)} of {result.inputs} inputs failed ({names}); the others' maps are written",
          file=sys.stderr)
    return 2


if __name__ == "__main__":
    # The tasks' function must be pickled by name, as saccade.batch's, not as this __main__'s.
    from saccade import batch

    sys.exit(batch.main())
