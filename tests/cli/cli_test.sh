#!/usr/bin/env bash
# Usage: cli_test.sh REACHGRAPH EXAMPLES_DIR
# Checks the commands' output shape and exit statuses on the shipped examples
# and on bad requests. Uses only bash, grep and the program itself.
set -uo pipefail
reachgraph=$1
examples=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
passed=0
failed=0

expect() {  # expect NAME EXPECTED_STATUS ACTUAL_STATUS [FILE PATTERN...]
  local name=$1 want=$2 got=$3
  shift 3
  local ok=1
  [ "$want" = "$got" ] || { echo "FAIL $name: exit $got, expected $want"; ok=0; }
  while [ $# -ge 2 ]; do
    if ! grep -q -- "$2" "$1"; then echo "FAIL $name: no '$2' in output"; ok=0; fi
    shift 2
  done
  if [ $ok = 1 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
}

"$reachgraph" cells >"$work/cells.json"
expect "cells" 0 $? "$work/cells.json" '"dual_ur5"' "$work/cells.json" '"shoulder_pan_joint"'

"$reachgraph" cells dual_ur5 --urdf >"$work/cell.json"
expect "cells NAME --urdf" 0 $? "$work/cell.json" '<robot name' "$work/cell.json" '"disposal_pose"'

"$reachgraph" cells no_such_cell >"$work/out" 2>"$work/err"
expect "cells unknown" 2 $? "$work/err" "no_such_cell"

for scene in experiment1 experiment2 clutter25 inline_cell; do
  "$reachgraph" check "$examples/$scene.json" >"$work/$scene.json" 2>"$work/err"
  expect "check $scene" 0 $? "$work/$scene.json" '"grasp_reports"' "$work/$scene.json" '"ur_analytic"'
done
# Experiment 1's obstacles stand in front of its targets: some grasps touch them.
expect "experiment1 obstacles touched" 0 0 "$work/experiment1.json" '"O4"' "$work/experiment1.json" '"O6"'
# A 7-joint arm is solved numerically, and its URScript refused: it is no UR.
"$reachgraph" check "$examples/panda_cell.json" >"$work/panda_cell.json" 2>"$work/err"
expect "check panda_cell" 0 $? "$work/panda_cell.json" '"grasp_reports"' "$work/panda_cell.json" '"numeric_dls"'
"$reachgraph" plan --urscript left "$examples/panda_cell.json" >"$work/out" 2>"$work/err"
expect "urscript for a Panda" 2 $? "$work/err" "is not a UR arm"
# The inline cell's own robot names and hand links come through.
expect "inline cell robots" 0 0 "$work/inline_cell.json" '"left"' "$work/inline_cell.json" '"right"'

echo '{}' >"$work/empty.json"
"$reachgraph" check "$work/empty.json" >"$work/out" 2>"$work/err"
expect "check {}" 2 $? "$work/out" '"/cell"' "$work/out" '"/objects"' "$work/out" '"/targets"'

printf '{"cell": "dual_ur5", "objects": [], "targets": [' >"$work/broken.json"
"$reachgraph" check "$work/broken.json" >"$work/out" 2>"$work/err"
expect "check broken JSON" 2 $? "$work/out" 'invalid-json'

sed 's/"radius": 0.03/"radius": -0.03/' "$examples/experiment1.json" >"$work/negative.json"
"$reachgraph" check "$work/negative.json" >"$work/out" 2>"$work/err"
expect "check negative radius" 2 $? "$work/out" '/objects/0/shape/radius'

"$reachgraph" check "$work/does-not-exist.json" >"$work/out" 2>"$work/err"
expect "check missing file" 1 $? "$work/err" "cannot open"

for scene in experiment1 experiment2 clutter25; do
  "$reachgraph" plan "$examples/$scene.json" >"$work/plan-$scene.json" 2>"$work/err"
  expect "plan $scene" 0 $? "$work/plan-$scene.json" '"solved": true' "$work/plan-$scene.json" '"sequence"'
done
"$reachgraph" plan "$examples/experiment1.json" --planner rrt_connect --seed 3 >"$work/plan-rrt.json" 2>"$work/err"
expect "plan --planner rrt_connect" 0 $? "$work/plan-rrt.json" '"planner": "rrt_connect"'
"$reachgraph" plan "$examples/experiment1.json" --format dot >"$work/graph.dot" 2>"$work/err"
expect "plan --format dot" 0 $? "$work/graph.dot" 'digraph task_graph' "$work/graph.dot" 'AND'
if command -v dot >/dev/null 2>&1; then
  dot -Tsvg "$work/graph.dot" >"$work/graph.svg" 2>"$work/err"
  expect "dot -Tsvg reads the graph" 0 $? "$work/graph.svg" '<svg'
fi
cat >"$work/far.json" <<'JSON'
{"cell": "dual_ur5",
 "objects": [{"id": "far", "shape": {"type": "cylinder", "radius": 0.03, "height": 0.12},
              "pose": {"position": {"x": 2.5, "y": 0.0, "z": 0.06}}}],
 "targets": [{"object": "far"}]}
JSON
"$reachgraph" plan "$work/far.json" >"$work/out" 2>"$work/err"
expect "plan with an unreachable target answers" 0 $? "$work/out" '"solved": false' "$work/out" '"reason"'
"$reachgraph" plan "$work/empty.json" >"$work/out" 2>"$work/err"
expect "plan {}" 2 $? "$work/out" '"/targets"'
"$reachgraph" plan "$examples/experiment1.json" --planner fastest >"$work/out" 2>"$work/err"
expect "plan --planner unknown" 2 $?

# verify: a plan the planner made passes; the same plan over another scene,
# or a broken document, does not.
for scene in experiment1 experiment2; do
  "$reachgraph" verify "$examples/$scene.json" "$work/plan-$scene.json" >"$work/out" 2>"$work/err"
  expect "verify $scene" 0 $? "$work/out" '^ok: 2 steps' "$work/out" ' 0 violations'
done
"$reachgraph" verify "$examples/clutter25.json" "$work/plan-clutter25.json" >"$work/out" 2>"$work/err"
expect "verify clutter25" 0 $? "$work/out" '^ok:' "$work/out" ' 0 violations'
# A partial plan: one target out of reach, the other planned, run and verified.
cat >"$work/partial.json" <<'JSON'
{"cell": "dual_ur5",
 "objects": [{"id": "far", "shape": {"type": "cylinder", "radius": 0.03, "height": 0.12},
              "pose": {"position": {"x": 2.5, "y": 0.0, "z": 0.06}}},
             {"id": "near", "shape": {"type": "cylinder", "radius": 0.03, "height": 0.12},
              "pose": {"position": {"x": 0.5, "y": 0.0, "z": 0.06}}}],
 "targets": [{"object": "far"}, {"object": "near"}]}
JSON
"$reachgraph" plan "$work/partial.json" >"$work/plan-partial.json" 2>"$work/err"
expect "plan partial" 0 $? "$work/plan-partial.json" '"solved": false' "$work/plan-partial.json" '"action": "grasp"'
"$reachgraph" verify "$work/partial.json" "$work/plan-partial.json" >"$work/out" 2>"$work/err"
expect "verify partial: the reached target" 0 $? "$work/out" '^ok: 1 steps'
"$reachgraph" verify "$examples/experiment1.json" "$work/plan-rrt.json" >"$work/out" 2>"$work/err"
expect "verify rrt_connect's plan" 0 $? "$work/out" '^ok:'
"$reachgraph" verify "$examples/experiment2.json" "$work/plan-experiment1.json" >"$work/out" 2>"$work/err"
expect "verify a plan over another scene" 3 $? "$work/out" '^step 1 R2 t=' "$work/out" '^FAILED:'
sed 's/"kind": "transport"/"kind": "fly"/' "$work/plan-experiment1.json" >"$work/broken.json"
"$reachgraph" verify "$examples/experiment1.json" "$work/broken.json" >"$work/out" 2>"$work/err"
expect "verify a broken result" 2 $? "$work/out" '/trajectory/segments/3/kind'
"$reachgraph" verify "$examples/experiment1.json" - <"$work/plan-experiment1.json" >"$work/out" 2>"$work/err"
expect "verify from standard input" 0 $? "$work/out" '^ok:'

# URScript for one arm.
"$reachgraph" plan "$examples/experiment1.json" --urscript R1 >"$work/r1.script" 2>"$work/err"
expect "plan --urscript R1" 0 $? "$work/r1.script" '^def reachgraph_R1():' "$work/r1.script" 'servoj(\[' \
  "$work/r1.script" '# grasp O' "$work/r1.script" '^reachgraph_R1()$'
# The step handshake by default; --sync none: the open-loop program.
expect "plan --urscript R1: the step handshake" 0 0 "$work/r1.script" '^  reachgraph_handshake(0, 1)' \
  "$work/r1.script" 'get_standard_digital_in(1)' "$work/r1.script" 'set_standard_digital_out(0, True)'
"$reachgraph" plan "$examples/experiment1.json" --urscript R1 --sync none >"$work/r1-open.script" 2>"$work/err"
expect "plan --urscript R1 --sync none" 0 $? "$work/r1-open.script" '^def reachgraph_R1():' \
  "$work/r1-open.script" '^# Start it together with the other arm'
! grep -q 'reachgraph_handshake\|standard_digital' "$work/r1-open.script"
expect "plan --sync none: no handshake" 0 $?
"$reachgraph" plan "$examples/experiment1.json" --urscript R2 --sync-output 2 --sync-input 5 >"$work/r2.script" 2>"$work/err"
expect "plan --urscript R2 --sync-output 2 --sync-input 5" 0 $? "$work/r2.script" 'set_standard_digital_out(3, True)' \
  "$work/r2.script" 'get_standard_digital_in(5)'
"$reachgraph" plan "$examples/experiment1.json" --urscript R1 --sync serial >"$work/out" 2>"$work/err"
expect "plan --sync serial" 2 $? "$work/err" "sync"
"$reachgraph" plan "$examples/experiment1.json" --urscript R1 --sync-output 7 >"$work/out" 2>"$work/err"
expect "plan --sync-output 7" 2 $? "$work/err" "sync-output"
"$reachgraph" plan "$examples/experiment1.json" --urscript R9 >"$work/out" 2>"$work/err"
expect "plan --urscript unknown robot" 2 $? "$work/err" "no robot named 'R9'"

echo "cli: $passed passed, $failed failed"
[ "$failed" = 0 ]
