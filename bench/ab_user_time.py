#!/usr/bin/env python3
"""Interleaved A/B of whole `quadtwist run` processes by user CPU time (docs/performance.md).

    python3 bench/ab_user_time.py ideal OLD_BINARY NEW_BINARY [MORE...]
    python3 bench/ab_user_time.py realistic OLD_BINARY NEW_BINARY

Runs every binary in turn, 7 rounds, and prints the median and minimum user time of each
(getrusage of the children): on a loaded machine, interleaving keeps the load the same for
both. `ideal` is paper-deadband for 200 s, `realistic` paper-realistic with stsmc for 100 s,
both with --no-timeseries.
"""
import resource
import statistics
import subprocess
import sys
import tempfile

CASES = {
    "ideal": ["paper-deadband", "--set", "duration=200"],
    "realistic": ["paper-realistic", "--controller", "stsmc", "--set", "duration=100"],
}


def main() -> int:
    if len(sys.argv) < 3 or sys.argv[1] not in CASES:
        print(__doc__)
        return 2
    case, binaries = sys.argv[1], sys.argv[2:]
    times = {b: [] for b in binaries}
    with tempfile.TemporaryDirectory() as out:
        for _ in range(7):
            for b in binaries:
                before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
                subprocess.run([b, "run", *CASES[case], "--no-plots", "--no-html",
                                "--no-timeseries", "--out", out],
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
                times[b].append(resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - before)
    for b in binaries:
        print(f"{case} {b}: median user {statistics.median(times[b]) * 1e3:.1f} ms, "
              f"min {min(times[b]) * 1e3:.1f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
