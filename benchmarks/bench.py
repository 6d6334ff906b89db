"""Benchmarks: CLI start-up against the interpreter floor, and library throughput over arrays.

    python benchmarks/bench.py            # everything
    python benchmarks/bench.py --cli      # wall time of each command
    python benchmarks/bench.py --array    # aerotrim.trim over 10^6 (speed, cg) pairs

The CLI figures are the best of N runs of the installed `aerotrim` script, each against the
best of N runs of `python -c "import numpy, typer, rich"` (the floor: the same interpreter
loading the three libraries every command needs). Goals (docs/performance.md): each command
within 1.5x the floor; at least 10^6 trim solutions per second, and at least 100x faster than
a Python loop of scalar calls. Run by hand; the test suite has no timing assertions.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import time

COMMANDS = [
    ["trim", "twin.toml", "--speed", "200"],
    ["trim", "twin.toml", "--speed", "200", "--json"],
    ["neutral-point", "twin.toml"],
    ["flaps", "twin.toml"],
    ["oei", "twin.toml", "--speed", "190"],
    ["explain", "44"],
    ["sweep", "trim", "twin.toml", "--speed", "150:300:10", "--cg", "0.2:0.35:0.05"],
]


def best_of(cmd: list[str], n: int) -> float:
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        times.append(time.perf_counter() - t0)
    return min(times)


def cli(n: int) -> None:
    exe = shutil.which("aerotrim") or os.path.join(os.path.dirname(sys.executable), "aerotrim")
    floor = best_of([sys.executable, "-c", "import numpy, typer, rich"], n)
    print(f"floor (python -c 'import numpy, typer, rich'): {floor * 1e3:7.1f} ms")
    for args in COMMANDS:
        t = best_of([exe, *args], n)
        verdict = "ok" if t <= 1.5 * floor else "over 1.5x"
        print(f"aerotrim {' '.join(args):<36} {t * 1e3:7.1f} ms  {t / floor:4.2f}x  {verdict}")


def array(n_points: int) -> None:
    import numpy as np

    import aerotrim

    ac = aerotrim.load_aircraft("twin")
    rng = np.random.default_rng(1)
    speed = rng.uniform(40.0, 90.0, n_points)
    cg = rng.uniform(0.15, 0.40, n_points)
    aerotrim.trim(ac, speed=speed[:10], cg=cg[:10])  # warm up
    best = float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        r = aerotrim.trim(ac, speed=speed, cg=cg)
        best = min(best, time.perf_counter() - t0)
    assert r.alpha_B.shape == (n_points,)
    rate = n_points / best
    print(f"aerotrim.trim, {n_points:.0e} (speed, cg) pairs in one call: {best * 1e3:.0f} ms, "
          f"{rate:.3g} solutions/s")
    m = 2000
    t0 = time.perf_counter()
    for i in range(m):
        aerotrim.trim(ac, speed=float(speed[i]), cg=float(cg[i]))
    loop_rate = m / (time.perf_counter() - t0)
    print(f"aerotrim.trim in a Python loop of scalar calls: {loop_rate:.3g} solutions/s; "
          f"the array call is {rate / loop_rate:.0f}x faster")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--cli", action="store_true")
    p.add_argument("--array", action="store_true")
    p.add_argument("-n", type=int, default=15, help="runs per command (best of)")
    p.add_argument("--points", type=int, default=1_000_000)
    a = p.parse_args()
    both = not (a.cli or a.array)
    print(f"python {sys.version.split()[0]} on {os.cpu_count()} cores")
    if a.cli or both:
        cli(a.n)
    if a.array or both:
        array(a.points)


if __name__ == "__main__":
    main()
