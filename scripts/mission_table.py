#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Trains a preset on every mission of a set from scripts/missions.py (5 seeds each) and
prints the table of the README: per mission how many greedy paths reach the goal, the
optimality gap (greedy steps / time-optimal steps; mean, worst and least) and the training
time, then the whole set.

  usage: scripts/mission_table.py tuning|heldout [--preset best] [--seeds 5]
                                  [--out results/missions] [--table-only] [-- TRAIN OPTIONS]
         (OCEANRL=path picks the executable)
"""
import argparse
import json
import os
import statistics
import subprocess
import sys


def run(exe, m, preset, seeds, folder, extra):
    cmd = [exe, "train", "--preset", preset, "--data", m["data"],
           "--start", "%.5f,%.5f" % tuple(m["start"]), "--goal", "%.5f,%.5f" % tuple(m["goal"]),
           "--vmax", str(m["vmax"]), "--seeds", "1-%d" % seeds, "--quiet", "--json",
           "--overwrite", "--out", folder] + extra
    if m["time_varying"]:
        cmd.append("--time-varying")
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("mission_table.py: %s failed:\n%s" % (m["label"], r.stderr))
    with open(os.path.join(folder, "result.json"), "w") as f:
        f.write(r.stdout)
    return json.loads(r.stdout)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("set")
    p.add_argument("--preset", default="best")
    p.add_argument("--seeds", type=int, default=5)
    p.add_argument("--out", default="results/missions")
    p.add_argument("--table-only", action="store_true")
    p.add_argument("extra", nargs="*")
    a = p.parse_args()
    os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    exe = os.environ.get("OCEANRL", "build/app/oceanrl")
    missions = json.load(open("resources/missions/%s.json" % a.set))["missions"]
    rows, gaps, times_per_300, reached_all, runs_all, stuck_all = [], [], [], 0, 0, 0
    for m in missions:
        folder = os.path.join(a.out, a.set, a.preset, m["label"])
        os.makedirs(os.path.dirname(folder), exist_ok=True)
        if a.table_only:
            r = json.load(open(os.path.join(folder, "result.json")))
        else:
            r = run(exe, m, a.preset, a.seeds, folder, a.extra)
        g = [x["optimality_gap"] for x in r["runs"] if x.get("optimality_gap")]
        t = [x["training_time_s"] for x in r["runs"]]
        stuck = sum(1 for x in r["runs"] if x["greedy"].get("stuck_at"))
        opt = r["runs"][0]["optimal_steps"]
        reached_all += len(g)
        runs_all += len(r["runs"])
        stuck_all += stuck
        gaps += g
        times_per_300 += [s * 300.0 / opt for s in t]
        rows.append("| %s | %s | %.0f | %.1f | %s | %d | %d/%d | %s | %s | %s | %.1f |" % (
            m["label"], os.path.basename(m["data"]).split("_")[0] + " " + os.path.basename(m["data"]).split("_")[1],
            m["straight_km"], m["vmax"], "varying" if m["time_varying"] else "static", opt,
            len(g), len(r["runs"]),
            "%.3f" % statistics.mean(g) if g else "-",
            "%.3f" % max(g) if len(g) == len(r["runs"]) else "fails",
            "%.3f" % min(g) if g else "-", statistics.median(t)))
        print(rows[-1], file=sys.stderr, flush=True)
    print("| mission | field | km | vmax m/s | currents | optimal steps | reach | gap mean | "
          "gap worst | gap least | train s (median) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for row in rows:
        print(row)
    print()
    print("%s set, preset %s: %d missions, %d of %d greedy paths reach the goal (%d end stuck); "
          "gap mean %s, worst %s, least %s; training %.2f s per 300 optimal steps (median; "
          "%.2f-%.2f)" % (
              a.set, a.preset, len(missions), reached_all, runs_all, stuck_all,
              "%.3f" % statistics.mean(gaps) if gaps else "-",
              "%.3f" % max(gaps) if reached_all == runs_all else "fails",
              "%.3f" % min(gaps) if gaps else "-", statistics.median(times_per_300),
              min(times_per_300), max(times_per_300)))


if __name__ == "__main__":
    main()
