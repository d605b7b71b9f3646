#!/usr/bin/python3
"""Times _core.crop from Python on the clouds bench_core wrote, against a numpy memcpy of the same
buffer in the same run, and reports what the binding adds over the C++ core's own time."""
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from aabb_body_filter import _core


def median_seconds(repetitions, work):
    work()
    times = []
    for _ in range(repetitions):
        start = time.perf_counter()
        work()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main(folder):
    folder = Path(folder)
    figures = json.loads((folder / "core.json").read_text())
    b = figures.pop("box")
    box = _core.Box(min=b["min"], max=b["max"], box_from_cloud=np.array(b["box_from_cloud"]).reshape(4, 4))
    print(f"{'cloud':36s} {'memcpy':>9s} {'binding':>9s} {'binding/memcpy':>15s} {'binding/core':>13s}")
    for name, cpp in figures.items():
        data = (folder / f"{name}.bin").read_bytes()
        layout = cpp["layout"]
        fields = [tuple(f) for f in layout.pop("fields")]
        repetitions = 40 if len(data) > 5_000_000 else 400
        src = np.frombuffer(data, dtype=np.uint8)
        dst = np.empty_like(src)
        memcpy_s = median_seconds(repetitions, lambda: np.copyto(dst, src))
        crop_s = median_seconds(repetitions, lambda: _core.crop(data=data, fields=fields, boxes=[box], **layout))
        # The C++ run's own core/memcpy ratio scales this run's memcpy to the core's time here.
        core_here = memcpy_s * cpp["core_s"] / cpp["memcpy_s"]
        print(f"{name:36s} {memcpy_s * 1e3:7.3f}ms {crop_s * 1e3:7.3f}ms {crop_s / memcpy_s:14.2f}x "
              f"{crop_s / core_here:12.2f}x")


if __name__ == "__main__":
    main(sys.argv[1])
