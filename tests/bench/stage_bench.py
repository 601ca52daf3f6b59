#!/usr/bin/env python3
"""The long-run stages of issue 20, timed as a user runs them: each a fresh process, its wall time and its peak
resident memory (the kernel's own ru_maxrss of the finished child), as rows/s and MB per stage.

    stage_bench.py --cli BUILD/app/northseek-cli [--dir /tmp/northseek-stage-bench] [--hours 7] [--rate-hz 1000]
                   [--runs 3]

Stages, all on inputs made here from fixed seeds (the same bytes every time):
  simulate   `northseek-cli simulate` of a static plan of --hours at --rate-hz into a session folder
  wc -l      the yardstick: `wc -l` of that session's samples.csv (the speed of reading the file at all)
  allan      `northseek-cli allan SESSION --taus log:100 --json`
  gui-open   `northseek --open SESSION --quit-when-drawn` (under xvfb-run without a display): until all drawn
  allan-2.52M, numpy-2.52M
             the same on a 7-hour 100 Hz session (2.52 M rows) against the plain-numpy script beside this
             one (allan_numpy.py, numpy.loadtxt + vectorised OADEV), which also checks that both curves agree
             to 1e-9; without numpy for the machine's python3 that line says so and no ratio is printed.
The figure of each stage is the median of --runs runs. The files stay in --dir for the next call (the session
is made again only when missing).
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def run_once(argv, stdout_path=None):
    """(wall seconds, peak resident MB, exit code) of one fresh process."""
    out = open(stdout_path, "wb") if stdout_path else subprocess.DEVNULL
    try:
        t0 = time.perf_counter()
        p = subprocess.Popen(argv, stdout=out, stderr=subprocess.PIPE)
        _, status, usage = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t0
        err = p.stderr.read().decode("utf-8", "replace")
        p.stderr.close()
        p.returncode = os.waitstatus_to_exitcode(status)
    finally:
        if stdout_path:
            out.close()
    if p.returncode != 0:
        sys.exit(f"stage_bench: {' '.join(argv)} exited {p.returncode}: {err.strip()[-400:]}")
    return wall, usage.ru_maxrss / 1024.0


def timed(argv, runs, stdout_path=None, before=None):
    walls, peaks = [], []
    for _ in range(runs):
        if before:
            before()
        w, m = run_once(argv, stdout_path)
        walls.append(w)
        peaks.append(m)
    return statistics.median(walls), statistics.median(peaks)


def static_plan(path, seconds):
    with open(path, "w", encoding="utf-8") as f:
        json.dump({"name": "Static stage-bench run", "description": "stage_bench.py", "scheme": "static",
                   "duration_s": seconds, "settle_s": 0, "warmup_s": 0}, f)


def simulate_argv(cli, plan, rate_hz, out):
    return [cli, "simulate", "--plan", plan, "--heading", "30", "--latitude", "29.5", "--rate-hz",
            str(rate_hz), "--seed", "1", "--out", out]


def rows_of(session):
    with open(os.path.join(session, "session.json"), encoding="utf-8") as f:
        return int(json.load(f)["samples"])


def row(stage, rows, wall, mb, ratio=None):
    r = f"{stage:<14} {rows:>11,} rows {wall:8.3f} s {rows / wall / 1e6:9.2f} M rows/s {mb:8.0f} MB"
    if ratio is not None:
        r += f"   {ratio:6.1f}x wc"
    print(r, flush=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--dir", default="/tmp/northseek-stage-bench")
    ap.add_argument("--hours", type=float, default=7.0)
    ap.add_argument("--rate-hz", type=float, default=1000.0)
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args()
    cli = os.path.abspath(a.cli)
    os.makedirs(a.dir, exist_ok=True)
    seconds = a.hours * 3600.0

    print(f"stage_bench: {os.cpu_count()} cores, {a.hours:g} h at {a.rate_hz:g} Hz, median of {a.runs} runs")
    plan = os.path.join(a.dir, "static.json")
    static_plan(plan, seconds)
    big = os.path.join(a.dir, "big")
    scratch = os.path.join(a.dir, "simulate-scratch")
    clear = lambda: shutil.rmtree(scratch, ignore_errors=True)
    wall, mb = timed(simulate_argv(cli, plan, a.rate_hz, scratch), a.runs, before=clear)
    rows = rows_of(scratch)
    if not os.path.exists(os.path.join(big, "session.json")):
        shutil.rmtree(big, ignore_errors=True)
        os.rename(scratch, big)
    clear()
    csv = os.path.join(big, "samples.csv")
    wc_wall, wc_mb = timed(["wc", "-l", csv], a.runs)
    row("simulate", rows, wall, mb, wall / wc_wall)
    row("wc -l", rows, wc_wall, wc_mb, 1.0)
    wall, mb = timed([cli, "allan", big, "--taus", "log:100", "--json"], a.runs)
    row("allan", rows, wall, mb, wall / wc_wall)
    # The GUI opening the session until all of it is drawn (--quit-when-drawn: read, replayed into every view,
    # Allan curve, one full render), under xvfb-run when there is no display; the whole process is timed.
    gui = os.path.join(os.path.dirname(cli), "northseek")
    xvfb = shutil.which("xvfb-run")
    display = os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    if os.path.exists(gui) and (display or xvfb):
        gui_argv = ([] if display else [xvfb, "-a"]) + [gui, "--open", big, "--quit-when-drawn"]
        wall, mb = timed(gui_argv, a.runs)
        row("gui-open", rows, wall, mb, wall / wc_wall)
    else:
        print("gui-open       no northseek beside the CLI, or no display and no xvfb-run: skipped")

    # 2.52 M rows: 7 h at 100 Hz, against numpy.
    small = os.path.join(a.dir, "small")
    if not os.path.exists(os.path.join(small, "session.json")):
        shutil.rmtree(small, ignore_errors=True)
        static_plan(os.path.join(a.dir, "static-7h.json"), 25200)
        run_once(simulate_argv(cli, os.path.join(a.dir, "static-7h.json"), 100, small))
    small_rows = rows_of(small)
    small_json = os.path.join(a.dir, "small-allan.json")
    wall, mb = timed([cli, "allan", small, "--taus", "log:100", "--json"], a.runs, stdout_path=small_json)
    row("allan-2.52M", small_rows, wall, mb)
    python = "/usr/bin/python3" if os.path.exists("/usr/bin/python3") else sys.executable
    numpy_argv = [python, os.path.join(HERE, "allan_numpy.py"), os.path.join(small, "samples.csv"), "--check",
                  small_json]
    probe = subprocess.run([python, "-c", "import numpy"], capture_output=True)
    if probe.returncode != 0:
        print(f"numpy-2.52M    numpy is not installed for {python}: no ratio (apt-get install python3-numpy)")
        return 0
    np_wall, np_mb = timed(numpy_argv, a.runs)
    row("numpy-2.52M", small_rows, np_wall, np_mb)
    print(f"allan vs numpy on {small_rows:,} rows: {np_wall / wall:.1f}x faster (goal >= 8x)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
