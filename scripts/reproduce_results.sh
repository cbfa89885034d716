#!/usr/bin/env bash
# The full benchmark behind docs/results.md: the paper's tables for the five small robots, the Panda table, the
# trap families' unseen splits, the multimodality study, the MotionBenchMaker sets, the baseline table and the MotionBenchMaker validity count.
# The benchmark steps resume if interrupted.
#
#   scripts/reproduce_results.sh PATH/TO/motionbenchmaker/panda [OUT_DIR]
set -euo pipefail
MBM=${1:?"give the folder holding the MotionBenchMaker Panda sets"}
OUT=${2:-results}
export OMP_WAIT_POLICY=PASSIVE
mkdir -p "$OUT"

mnp-drake benchmark --robots point2d rigid2d link2 link3 point3d --envs 5 --queries 10 \
  --learned-time-limit 1 --baseline-time-limit 5 --workers 1 --out "$OUT/small_robots"

mnp-drake benchmark --robots panda --model panda=panda_cubes --envs 5 --queries 4 --workers 2 \
  --planners mnp_origin mnp mpnet_hr bitstar_40 bitstar_10 --learned-time-limit 1 --baseline-time-limit 20 \
  --out "$OUT/panda_cubes"

for m in "point2d traps2d" "rigid2d traps2d_wide"; do
  set -- $m
  mnp-drake benchmark --robots "$1" --family "$2" --planners mnp_origin mnp uninformed_origin uninformed mpnet_hr \
    rrtconnect --model "$1=$2" --splits unseen --envs 100 --queries 10 --learned-time-limit 1 \
    --baseline-time-limit 1 --workers 2 --out "$OUT/$2_unseen100"
done

mnp-drake multimodality --png "$OUT/multimodality.png" --envs 100 --states 50 | tee "$OUT/multimodality.txt"
mnp-drake multimodality --sigma-scale 16 --png "$OUT/multimodality_sigma16.png" --envs 100 --states 50 \
  | tee "$OUT/multimodality_sigma16.txt"

sets=()
for s in "$MBM"/*/; do sets+=("$s"); done
mnp-drake import-mbm "${sets[@]}" --limit 10 --out "$OUT/mbm_problems.json"
mnp-drake benchmark --problems "$OUT/mbm_problems.json" --model panda=panda_shelves \
  --planners mnp mnp_rrtconnect bitstar rrtconnect --learned-time-limit 5 --baseline-time-limit 10 --out "$OUT/motionbenchmaker"

python "$(dirname "$0")/baseline_table.py" --queries 10 --time-limit 10 --workers 1 --out "$OUT/baselines.json" > "$OUT/baselines.md"
python "$(dirname "$0")/mbm_validity.py" "$MBM" > "$OUT/mbm_validity.txt"
