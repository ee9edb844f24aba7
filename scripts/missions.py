#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Random missions on the bundled fields, for measuring the learner on missions it was
never tuned on.

Each mission is a start and a goal in water, connected through it (the time-optimal planner
reaches the goal with the default obstacles: the model's land, the GSHHG coast and the
200 m clearance), on one of six bundled fields, with a vehicle speed of 0.5, 1 or 1.5 m/s
and, on fields with hourly to three-hourly times, time-varying currents for about a third.
Missions run from 8 km to about half the field's diagonal; about a third are drawn so that
the way through water is at least 5% longer than the straight line (round an island or a
headland).

Two sets, each from its own generator seed, fixed here:
  tuning   seed 1          what settings may be tuned on
  heldout  seed 20261220   what is reported (README); never tuned on

  usage: scripts/missions.py tuning|heldout [--count N] [--out FILE]
         (default 40 missions, resources/missions/SET.json; OCEANRL=path picks the executable)
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile

SEEDS = {"tuning": 1, "heldout": 20261220}

# Field, and whether its times are close enough for time-varying missions.
FIELDS = [
    ("data/caroms_scb_san_pedro_bay_surface_20220101.nc", True),
    ("data/roms_doppio_gulf_of_maine_his_20171101.nc", True),
    ("data/rtofs_washington_coast_surface_20241028.nc", True),
    ("data/roms_nordic4km_norway_avg_subset_20160202.nc", False),
    ("data/roms_wcofs_ncal_offshore_surface_20220728.nc", False),
    ("data/hfradar_santa_barbara_channel_2km_20171031T16.nc", False),
]
SPEEDS = [0.5, 1.0, 1.5]
MAX_OPTIMAL_STEPS = 600  # 50 h at 300 s: keeps one training run to seconds


def km(a, b):
    """Great-circle kilometres (a sphere of 6371 km: only to sort missions by length)."""
    la1, la2 = math.radians(a[1]), math.radians(b[1])
    dl = math.radians(b[0] - a[0])
    c = math.sin(la1) * math.sin(la2) + math.cos(la1) * math.cos(la2) * math.cos(dl)
    return 6371.0 * math.acos(max(-1.0, min(1.0, c)))


def info(exe, path):
    out = subprocess.run([exe, "info", path, "--json"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def optimal(exe, mission, quick=False):
    """The planner's summary for a mission, or None where it is refused or unreachable.
    quick: the model's land alone on a coarse grid, a first test that costs a tenth."""
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [exe, "optimal", "--data", mission["data"], "--out", tmp, "--overwrite", "--quiet",
               "--json", "--start", "%.5f,%.5f" % tuple(mission["start"]),
               "--goal", "%.5f,%.5f" % tuple(mission["goal"]), "--vmax", str(mission["vmax"])]
        if quick:
            cmd += ["--coast", "none", "--clearance", "0", "--resolution", "100"]
        if mission["time_varying"]:
            cmd.append("--time-varying")
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            return None
        s = json.loads(r.stdout)
        return s  # `optimal` fails when the goal cannot be reached


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("set", choices=sorted(SEEDS))
    p.add_argument("--count", type=int, default=40)
    p.add_argument("--out")
    a = p.parse_args()
    os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    exe = os.environ.get("OCEANRL", "build/app/oceanrl")
    rng = random.Random(SEEDS[a.set])
    boxes = {}
    for path, _ in FIELDS:
        d = info(exe, path)
        boxes[path] = (d["lon_range"], d["lat_range"], d["times"]["count"])
    missions, tries = [], 0
    while len(missions) < a.count:
        tries += 1
        if tries > 200 * a.count:
            sys.exit("missions.py: could not draw %d missions" % a.count)
        path, hourly = FIELDS[len(missions) % len(FIELDS)]
        (lo0, lo1), (la0, la1), times = boxes[path]
        start = [rng.uniform(lo0, lo1), rng.uniform(la0, la1)]
        goal = [rng.uniform(lo0, lo1), rng.uniform(la0, la1)]
        vmax = rng.choice(SPEEDS)
        time_varying = hourly and times > 2 and rng.random() < 0.35
        diagonal = km([lo0, la0], [lo1, la1])
        length = km(start, goal)
        # At most half the diagonal, and short enough to fly in MAX_OPTIMAL_STEPS in still water.
        reach = 0.8 * MAX_OPTIMAL_STEPS * 300.0 * vmax / 1000.0
        if not 8.0 <= length <= min(max(10.0, 0.5 * diagonal), reach):
            continue
        m = {"data": path, "start": [round(start[0], 5), round(start[1], 5)],
             "goal": [round(goal[0], 5), round(goal[1], 5)], "vmax": vmax,
             "time_varying": time_varying}
        round_land = len(missions) % 3 == 2  # every third: a way round land
        q = optimal(exe, m, quick=True)
        if q is None or q["optimal_steps"] > 1.2 * MAX_OPTIMAL_STEPS or (
                round_land and (q["water_route_m"] or 0) < 1.05 * q["straight_line_distance_m"]):
            continue
        s = optimal(exe, m)
        if s is None or s["optimal_steps"] is None or s["optimal_steps"] > MAX_OPTIMAL_STEPS:
            continue
        # No water route where the route's nodes are coarser than a passage the planner used.
        detour = (s["water_route_m"] or s["straight_line_distance_m"]) / s["straight_line_distance_m"]
        if round_land and detour < 1.05:
            continue
        m["label"] = "%s_%02d" % (a.set, len(missions) + 1)
        m["straight_km"] = round(length, 2)
        m["water_route_ratio"] = round(detour, 3)
        m["optimal_steps"] = s["optimal_steps"]
        missions.append(m)
        print("%-12s %-52s %6.1f km  vmax %.1f  %s  %d optimal steps" % (
            m["label"], path, length, m["vmax"], "time-varying" if m["time_varying"] else "static",
            m["optimal_steps"]), file=sys.stderr)
    out = a.out or "resources/missions/%s.json" % a.set
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w") as f:
        json.dump({"set": a.set, "generator_seed": SEEDS[a.set], "missions": missions}, f, indent=1)
        f.write("\n")
    print("wrote %s (%d missions, %d draws)" % (out, len(missions), tries), file=sys.stderr)


if __name__ == "__main__":
    main()
