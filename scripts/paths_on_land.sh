#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Counts the points of every greedy path under a folder that lie on land by GMT's own test
# against GSHHG at full resolution (`gmt select -Ns/k -Df`, an independent client; Debian's
# gmt and gmt-gshhg-full), and between the points: each segment is sampled every 50 m.
#   usage: scripts/paths_on_land.sh [FOLDER]   (default results/missions)
set -euo pipefail
cd "$(dirname "$0")/.."
root=${1:-results/missions}
command -v gmt >/dev/null || { echo "paths_on_land.sh: needs gmt and gmt-gshhg-full" >&2; exit 1; }
paths=0 onland=0 points=0
while IFS= read -r -d '' csv; do
  paths=$((paths + 1))
  sampled=$(python3 - "$csv" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
pts = [(float(r["lon"]), float(r["lat"])) for r in rows]
out = []
for (a, b) in zip(pts, pts[1:]):
    dx = (b[0] - a[0]) * 111320 * math.cos(math.radians(a[1])); dy = (b[1] - a[1]) * 110540
    n = max(1, int(math.hypot(dx, dy) / 50))
    for k in range(n):
        t = k / n
        out.append("%.7f %.7f" % (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
out.append("%.7f %.7f" % pts[-1])
print("\n".join(out))
PY
)
  points=$((points + $(printf '%s\n' "$sampled" | wc -l)))
  dry=$(printf '%s\n' "$sampled" | gmt select -Ns/k -Df 2>/dev/null | wc -l)
  if ((dry > 0)); then
    onland=$((onland + 1))
    echo "$csv: $dry of its sampled points on land" >&2
  fi
done < <(find "$root" -name greedy_path.csv -not -path '*/.*' -print0)
echo "$paths greedy paths, $points points sampled every 50 m: $onland paths touch GSHHG land"
