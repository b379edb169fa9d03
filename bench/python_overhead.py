#!/usr/bin/env python3
"""The Python module's overhead over the C++ API, on the cooking domain (goal: within 10 %).

Times, best of several repetitions, exactly what bench_api_overhead does in C++: Domain.plan of
every cooking problem in both belief models, and Domain.sweep of the paper sweep (both models,
one thread); runs that C++ program for its figures and prints both with the overhead. Then plans
with 1 and 4 Python threads at once (the GIL is released while planning) and prints the speed-up.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [--cxx build/bench/bench_api_overhead] [REPETITIONS]
"""

import argparse
import pathlib
import subprocess
import threading
import time

import hatp

REPO = pathlib.Path(__file__).resolve().parents[1]


def best(repetitions, work):
    times = []
    for _ in range(repetitions):
        start = time.perf_counter()
        count = work()
        times.append((time.perf_counter() - start, count))
    return min(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("repetitions", nargs="?", type=int, default=20)
    parser.add_argument("--cxx", default=str(REPO / "build" / "bench" / "bench_api_overhead"))
    args = parser.parse_args()

    domain = hatp.load(REPO / "examples" / "cooking.hatp")
    problems = domain.problems
    plans_per_round = 50

    def plan_round():
        calls = 0
        for _ in range(plans_per_round):
            for problem in problems:
                for beliefs in ("observed", "omniscient"):
                    domain.plan(problem, beliefs=beliefs)
                    calls += 1
        return calls

    seconds, calls = best(args.repetitions, plan_round)
    python_plan_us = seconds / calls * 1e6
    python_sweep_ms = best(args.repetitions, lambda: len(domain.sweep("paper", jobs=1)))[0] * 1e3

    cxx = subprocess.run([args.cxx, str(args.repetitions)], capture_output=True, text=True, check=True).stdout
    figures = dict(line.split() for line in cxx.splitlines())
    cxx_plan_us, cxx_sweep_ms = float(figures["plan_us_per_call"]), float(figures["sweep_ms"])

    print(f"{'':24} {'C++':>10} {'Python':>10} {'overhead':>9}")
    print(f"{'plan (us per call)':24} {cxx_plan_us:10.2f} {python_plan_us:10.2f} {100 * (python_plan_us / cxx_plan_us - 1):8.1f}%")
    print(f"{'sweep paper (ms)':24} {cxx_sweep_ms:10.2f} {python_sweep_ms:10.2f} {100 * (python_sweep_ms / cxx_sweep_ms - 1):8.1f}%")

    # Threads: the same total work (8 box `full` sweeps, each large enough to dwarf starting a
    # thread) on 1 and on 4 threads.
    box = hatp.load(REPO / "examples" / "box.hatp")

    def threaded(thread_count, sweeps_in_total=8):
        def worker():
            for _ in range(sweeps_in_total // thread_count):
                box.sweep("full", jobs=1)
        threads = [threading.Thread(target=worker) for _ in range(thread_count)]
        start = time.perf_counter()
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
        return time.perf_counter() - start

    one = min(threaded(1) for _ in range(3))
    four = min(threaded(4) for _ in range(3))
    print(f"8 box sweeps on 1 thread: {one * 1e3:.1f} ms; on 4 threads: {four * 1e3:.1f} ms "
          f"(speed-up {one / four:.2f}x; {len(__import__('os').sched_getaffinity(0))} cores available)")


if __name__ == "__main__":
    main()
