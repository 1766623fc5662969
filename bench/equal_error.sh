#!/usr/bin/env bash
# The equal-error table of docs/BENCHMARKS.md ("Equal error"): the suite's methods and a peer
# (rpkCpp, ../shared/peers/README.md) on the Cornell box at 256x256, each run as one whole
# process (start-up, solve, image) and timed by /usr/bin/time, the configurations in turn for
# ROUNDS rounds (medians), then each image compared with two path-traced references by
# `radiosity compare` (worst surface, RMSE, 16x16 blocks).
#
# Usage: bench/equal_error.sh OUTDIR
#   RADIOSITY  the suite's binary (default build/default/bin/radiosity)
#   BASE       an earlier suite binary to measure beside it (optional: the baseline rows)
#   RPK, MGF   rpkCpp's binary and the converted scene (optional: the peer's rows)
#   REF1, REF2 path-traced references (default: made here, 256 paths a pixel, seeds 1 and 2)
#   ROUNDS     rounds (default 3)
#   PEERS      the folder of pic2pfm.py (default ../shared/peers beside the main checkout)
set -euo pipefail
out=${1:?usage: bench/equal_error.sh OUTDIR}
mkdir -p "$out"
here=$(cd "$(dirname "$0")/.." && pwd)
R=${RADIOSITY:-$here/build/default/bin/radiosity}
ROUNDS=${ROUNDS:-3}
times="$out/times.txt"
: > "$times"
if [ -z "${REF1:-}" ]; then
  for s in 1 2; do
    "$R" pathtrace cornell --size 256x256 --spp 256 --seed $s --quiet --hdr "$out/ref$s.pfm"
  done
  REF1=$out/ref1.pfm REF2=$out/ref2.pfm
fi
view="--size 256x256 --quiet"
timed() { # tag command...
  local tag=$1; shift
  /usr/bin/time -f "$tag %e %U %S %M" -a -o "$times" "$@" > /dev/null 2>&1
}
suite() { # tag binary options...
  local tag=$1 bin=$2; shift 2
  timed "$tag" "$bin" solve cornell $view --hdr "$out/$tag.pfm" "$@"
}
rpk() { # tag iterations options...
  local tag=$1 n=$2; shift 2
  timed "$tag" "$RPK" "$MGF" -raytracing-method none -radiance-method Galerkin -iterations "$n" \
    -save-modulo $((n - 1)) "$@" -width 256 -height 256 -eyepoint 0.278 0.273 -0.8 \
    -center 0.278 0.273 0.28 -updir 0 1 0 -fov 19.65385 -raycast \
    -radiance-image-savefile "$out/$tag.pic"
}
for round in $(seq "$ROUNDS"); do
  if [ -n "${RPK:-}" ]; then
    rpk rpk_it5 5; rpk rpk_it6 6; rpk rpk_fine 6 -gr-link-error-threshold 3e-6
  fi
  suite info_start "$R" --final-gather 0 --method hierarchical --epsilon 0.5 # start-up floor
  suite defaults "$R"
  suite hier_5e-4 "$R" --method hierarchical --epsilon 5e-4
  suite hier_2e-4 "$R" --method hierarchical --epsilon 2e-4
  suite hier_5e-5 "$R" --method hierarchical --epsilon 5e-5
  suite refine_0.25 "$R" --refine-display 0.25
  suite refine_0.15 "$R" --refine-display 0.15
  suite prog_40 "$R" --method progressive --element-size 40
  suite prog_def "$R" --method progressive
  if [ -n "${BASE:-}" ]; then
    suite base_defaults "$BASE"
    suite base_hier "$BASE" --method hierarchical
  fi
done
if [ -n "${RPK:-}" ]; then
  for t in rpk_it5 rpk_it6 rpk_fine; do
    python3 "${PEERS:-/work/shared/peers}/pic2pfm.py" "$out/$t.pic" "$out/$t.pfm"
  done
fi
for f in "$out"/*.pfm; do
  t=$(basename "$f" .pfm)
  case $t in ref1 | ref2) continue ;; esac
  "$R" compare cornell "$f" "$REF1" --reference2 "$REF2" --json > "$out/$t.cmp.json"
done
python3 - "$out" <<'EOF'
import json, os, statistics, sys
out = sys.argv[1]
rows = {}
for line in open(os.path.join(out, "times.txt")):
    p = line.split()
    if len(p) != 5 or p[0].startswith("Command"): continue
    rows.setdefault(p[0], []).append((float(p[1]), float(p[2]) + float(p[3]), int(p[4])))
print("| run | worst surface | RMSE | worst block | blocks p95 | wall s | CPU s | peak MiB |")
print("|---|---|---|---|---|---|---|---|")
for tag, runs in rows.items():
    cmp = os.path.join(out, tag + ".cmp.json")
    if os.path.exists(cmp):
        j = json.load(open(cmp))
        err = "%+.2f%% %s" % (100 * j["worst"]["error"], j["worst"]["surface"])
        rmse = "%.2f%%" % (100 * j["rmse"])
        b = j["blocks"]
        blk = "%+.1f%%" % (100 * b["worst"]["error"]) if "worst" in b else "-"
        p95 = "%.1f%%" % (100 * b["p95"])
    else:
        err = rmse = blk = p95 = "-"
    wall = statistics.median(r[0] for r in runs)
    cpu = statistics.median(r[1] for r in runs)
    mib = statistics.median(r[2] for r in runs) / 1024
    print("| %s | %s | %s | %s | %s | %.2f | %.2f | %.0f |" % (tag, err, rmse, blk, p95, wall, cpu, mib))
EOF
