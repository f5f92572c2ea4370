#!/usr/bin/env python3
"""Times whole runs of a command: wall clock and CPU (user + sys) per run.

/usr/bin/time reports in 10 ms steps, too coarse for a run of a few milliseconds; this uses
time.perf_counter for the wall clock and wait4's rusage (microseconds) for the CPU time of the
child. Prints the median and best of each, and MB/s when --bytes is given.

Usage: time_process.py --runs 11 [--bytes N] [--label TEXT] -- COMMAND ARGS...
"""

import argparse
import os
import statistics
import subprocess
import sys
import time


def run_once(cmd):
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    # wait4 rather than communicate(): it returns the child's own resource usage.
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    stderr = proc.stderr.read().decode(errors="replace")
    proc.stderr.close()
    code = os.waitstatus_to_exitcode(status)
    if code != 0:
        sys.exit(f"{' '.join(cmd)} exited {code}; the benchmark wants a clean file:\n{stderr}")
    return wall, usage.ru_utime + usage.ru_stime


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=11)
    ap.add_argument("--bytes", type=int, default=0)
    ap.add_argument("--label", default="")
    ap.add_argument("cmd", nargs=argparse.REMAINDER)
    args = ap.parse_args()
    cmd = args.cmd[1:] if args.cmd and args.cmd[0] == "--" else args.cmd
    if not cmd:
        ap.error("no command given")
    run_once(cmd)  # warm the page cache and the dynamic loader
    walls, cpus = zip(*(run_once(cmd) for _ in range(args.runs)))
    wall, cpu = statistics.median(walls), statistics.median(cpus)
    line = (f"{args.label:<22} wall median {wall * 1e3:8.2f} ms (best {min(walls) * 1e3:8.2f})"
            f"  cpu median {cpu * 1e3:8.2f} ms (best {min(cpus) * 1e3:8.2f})")
    if args.bytes:
        mb = args.bytes / 1e6
        line += f"\n{'':<22} {mb:.3f} MB: {mb / wall:.1f} MB/s by wall time, {mb / cpu:.1f} MB/s by cpu time"
    print(line)


if __name__ == "__main__":
    main()
