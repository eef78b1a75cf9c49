#!/usr/bin/env python3
"""Side-by-side benchmark: sixbar solve-system against PHCpack, in one run, same thread count.

For each system (Bertini input under examples/systems/) it runs
  sixbar   `sixbar solve-system FILE --threads T` (total-degree start, gamma trick)
  phc -b   PHCpack's blackbox solver with T tasks (`phc -b -tT`; it picks its own start system:
           total degree, linear-product or polyhedral homotopies)
  phc -p   PHCpack's path tracker with T tasks (`phc -p -tT`) on the same total-degree start system
           v_i^{d_i} - 1 that sixbar uses (written by the phc_files driver next to this script)
and prints a Markdown table: wall time, paths, paths/s, distinct finite nonsingular solutions and the
paths that ended neither there nor at infinity. PHCpack's endpoints are classified here the same way for
both PHCpack runs: regular when its inverse condition estimate rco > 1e-8 and its residual < 1e-8,
at infinity when a coordinate exceeds 1e8, and only endpoints that reached t = 1 count as solutions;
distinct when no earlier regular endpoint is within 1e-6.

Usage: python3 bench/homotopy_vs_phcpack/run.py [--build build] [--threads 2] [--systems katsura-10 ...]
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


TIMEOUT = None  # seconds per solver run; set from --timeout


class TimedOut(Exception):
    pass


def timed(command, cwd, stdin=None):
    t0 = time.monotonic()
    try:
        result = subprocess.run(command, cwd=cwd, input=stdin, capture_output=True, text=True, timeout=TIMEOUT)
    except subprocess.TimeoutExpired:
        raise TimedOut()
    seconds = time.monotonic() - t0
    if result.returncode != 0:
        sys.exit(f"failed ({result.returncode}): {' '.join(command)}\n{result.stdout[-2000:]}\n{result.stderr[-2000:]}")
    return seconds


def phc_solution_list(path):
    """Endpoints of the last "THE SOLUTIONS" list in a PHCpack file: (coordinates, t, rco, res)."""
    text = open(path).read()
    at = text.rfind("THE SOLUTIONS")
    if at < 0:
        return []
    endpoints, x, t = [], [], 0
    for line in text[at:].splitlines():
        m = re.match(r"\s*v(\d+)\s*:\s*(\S+)\s+(\S+)", line)
        if m:
            x.append(complex(float(m.group(2)), float(m.group(3))))
            continue
        m = re.match(r"t :\s*(\S+)\s+(\S+)", line)
        if m:
            t = complex(float(m.group(1)), float(m.group(2)))
            continue
        m = re.match(r"== err :\s*(\S+)\s*= rco :\s*(\S+)\s*= res :\s*(\S+)", line)
        if m:
            endpoints.append((x, t, float(m.group(2)), float(m.group(3))))
            x = []
    return endpoints


def classify(endpoints):
    """(distinct regular solutions at t = 1, endpoints beyond 1e8, the rest: stopped before t = 1 or not regular)."""
    distinct, infinite, other = [], 0, 0
    for x, t, rco, res in endpoints:
        if not x or max(abs(v) for v in x) > 1e8:
            infinite += 1
        elif abs(t.real - 1) < 1e-8 and rco > 1e-8 and res < 1e-8:  # phc keeps other data in Im t
            scale = lambda v: max(1.0, abs(v))
            if not any(max(abs(a - b) / scale(b) for a, b in zip(x, y)) < 1e-6 for y in distinct):
                distinct.append(x)
        else:
            other += 1
    return len(distinct), infinite, other


def phc_start_count(output):
    """Paths PHCpack's blackbox tracked: the sizes of its START SOLUTIONS lists."""
    lines = open(output).read().splitlines()
    total = 0
    for i, line in enumerate(lines[:-1]):
        if line.startswith("START SOLUTIONS"):
            m = re.match(r"\s*(\d+)\s+\d+", lines[i + 1])
            if m:
                total += int(m.group(1))
    return total or None


def run_system(name, build, threads, work):
    source = os.path.join(ROOT, "examples", "systems", f"{name}.input")
    here = os.path.join(work, name)
    os.makedirs(here)
    rows = []

    out = os.path.join(here, "sixbar")
    wall = timed([os.path.join(build, "sixbar"), "solve-system", source, "--out", out, "--threads", str(threads),
                  "--quiet"], here)
    s = json.load(open(os.path.join(out, "summary.json")))
    rows.append(("sixbar solve-system", wall, s["paths"], s["nonsingular_finite"], s["at_infinity"],
                 s["singular"] + s["failed"], f"solve {s['seconds']:.3f} s; {s['failed']} failed, {s['singular']} singular"))

    timed([os.path.join(build, "bench", "homotopy_vs_phcpack", "phc_files"), source, here], here)
    b = os.path.join(here, "phc_b")
    os.makedirs(b)
    shutil.copy(os.path.join(here, "target.phc"), os.path.join(b, "system.phc"))
    try:
        wall = timed(["phc", "-b", f"-t{threads}", "system.phc", "system.out"], b)
        found, infinite, other = classify(phc_solution_list(os.path.join(b, "system.phc")))
        rows.append((f"phc -b -t{threads}", wall, phc_start_count(os.path.join(b, "system.out")), found, infinite,
                     other, "blackbox: its own start systems"))
    except TimedOut:
        rows.append((f"phc -b -t{threads}", TIMEOUT, None, "-", "-", "-", f"stopped after {TIMEOUT} s (--timeout)"))

    p = os.path.join(here, "phc_p")
    os.makedirs(p)
    for f in ("target.phc", "start.phc"):
        shutil.copy(os.path.join(here, f), p)
    # Answers to phc -p's prompts: target file, output file, start file, homotopy menu, tracker menu, no monitor.
    try:
        wall = timed(["phc", "-p", f"-t{threads}"], p, stdin="target.phc\ntracked.out\nstart.phc\n0\n0\nn\n")
        endpoints = phc_solution_list(os.path.join(p, "tracked.out"))
        found, infinite, other = classify(endpoints)
        rows.append((f"phc -p -t{threads}", wall, len(endpoints), found, infinite, other,
                     "same total-degree start system"))
    except TimedOut:
        rows.append((f"phc -p -t{threads}", TIMEOUT, None, "-", "-", "-", f"stopped after {TIMEOUT} s (--timeout)"))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--systems", nargs="+", default=["katsura-10", "katsura-12", "cyclic-7"])
    parser.add_argument("--keep", action="store_true", help="keep the work directory")
    parser.add_argument("--timeout", type=float, default=None, help="stop a solver run after this many seconds")
    args = parser.parse_args()
    global TIMEOUT
    TIMEOUT = args.timeout
    args.build = os.path.abspath(args.build)
    if shutil.which("phc") is None:
        sys.exit("phc is not on PATH (Debian package phcpack; scripts/install-deps.sh installs it)")
    work = tempfile.mkdtemp(prefix="sixbar_vs_phc_")
    cpu = subprocess.run("lscpu | grep 'Model name' | sed 's/.*: *//'", shell=True, capture_output=True, text=True)
    print(f"machine: {cpu.stdout.strip()}, nproc {os.cpu_count()}, threads {args.threads}, "
          f"load average before {os.getloadavg()[0]:.2f}")
    print()
    print("| system | solver | wall s | paths | paths/s | finite nonsingular | at infinity | other | notes |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---|")
    for name in args.systems:
        for solver, wall, paths, found, infinite, other, notes in run_system(name, args.build, args.threads, work):
            rate = f"{paths / wall:.0f}" if paths else "-"
            wall = f"> {wall:.0f}" if found == "-" else f"{wall:.2f}"
            print(f"| {name} | {solver} | {wall} | {paths if paths else '-'} | {rate} | {found} | {infinite} | "
                  f"{other} | {notes} |", flush=True)
    print(f"\nload average after {os.getloadavg()[0]:.2f}")
    if not args.keep:
        shutil.rmtree(work)
    else:
        print(f"work directory: {work}")


if __name__ == "__main__":
    main()
