#!/usr/bin/env bash
# Usage: smoke_test.sh REACHGRAPH_SERVER EXAMPLES_DIR REACHGRAPH
# curl against a real reachgraph-server on a free loopback port: submit and
# wait, poll, list, cancel, bad input of every kind, auth, idempotency, and a
# kill -9 in the middle of work followed by a restart on the same database.
set -uo pipefail
server=$1
examples=$2
cli=$3
work=$(mktemp -d)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -9 "$pid" 2>/dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT
passed=0
failed=0
check() {  # check NAME CONDITION-RESULT(0/1) [DETAIL]
  if [ "$2" = 0 ]; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL $1 ${3:-}"; fi
}

source "$(dirname "$0")/../../scripts/lib/listening_port.sh"
start() {  # start NAME ARGS... -> sets $port, appends to pids
  local log="$work/$1.log"
  shift
  "$server" --port 0 "$@" >"$log" 2>&1 &
  pids+=($!)
  disown $!  # no "Killed" notice when the test kills it
  port=$(listening_port "$log" "${pids[-1]}" 100) && return 0
  echo "server did not start: $(cat "$log")"
  exit 1
}

status() {  # status METHOD PATH [curl args...] -> HTTP status; body in $work/body
  local method=$1 path=$2
  shift 2
  # Bounded: the longest wait the server may hold an answer is 60 s.
  curl -s --connect-timeout 10 --max-time 120 -o "$work/body" -w '%{http_code}' -X "$method" "$@" "http://127.0.0.1:$port$path"
}
json_post() { status POST "$1" -H 'Content-Type: application/json' --data-binary "$2" "${@:3}"; }
body_has() { grep -q -- "$1" "$work/body"; echo $?; }

start main --db "$work/jobs.db" --max-body-bytes 200000 --workers 2 --queue-size 8
[ "$(status GET /healthz)" = 200 ]; check healthz $?
[ "$(status GET /readyz)" = 200 ]; check readyz $?

code=$(json_post '/v1/plans?wait=30' "@$examples/experiment1.json")
[ "$code" = 201 ]; check "submit and wait: 201" $? "got $code"
check "submit and wait: solved" "$(body_has '"solved":true')"
id=$(grep -o '"id":"[0-9a-f]*"' "$work/body" | head -1 | cut -d'"' -f4)
[ "$(status GET "/v1/plans/$id")" = 200 ]; check "poll" $?
check "poll: succeeded" "$(body_has '"status":"succeeded"')"
"$cli" verify "$examples/experiment1.json" "$work/body" >"$work/verify" 2>&1
check "the service's plan verifies" $? "$(tail -1 "$work/verify")"
[ "$(status DELETE "/v1/plans/$id")" = 409 ]; check "cancel finished: 409" $?
code=$(json_post '/v1/plans?wait=60' "@$examples/clutter25.json")
[ "$code" = 201 ]; check "clutter25 over HTTP: 201" $? "got $code"
check "clutter25 over HTTP: solved" "$(body_has '"solved":true')"
"$cli" verify "$examples/clutter25.json" "$work/body" >"$work/verify" 2>&1
check "clutter25 over HTTP verifies" $? "$(tail -1 "$work/verify")"
code=$(json_post '/v1/plans?wait=60' "@$examples/clutter25.json")
[ "$code" = 201 ]; check "the same request again: 201" $? "got $code"
check "the same request again: its kept plan" "$(body_has '"from_cache":true')"
# Another seed: a request the service has not planned (the same one again
# would be answered at once from its kept result, with nothing to cancel).
sed 's/"seed": 3,/"seed": 4,/' "$examples/clutter25.json" >"$work/clutter25-seed4.json"
json_post /v1/plans "@$work/clutter25-seed4.json" >/dev/null
pending=$(grep -o '"id":"[0-9a-f]*"' "$work/body" | head -1 | cut -d'"' -f4)
[ "$(status DELETE "/v1/plans/$pending")" = 200 ]; check "cancel a queued or running job: 200" $?
check "cancelled" "$(body_has '"status":"cancelled"')"
[ "$(status GET "/v1/plans/$id/graph")" = 200 ]; check "graph json" $?
check "graph json: nodes" "$(body_has '"nodes"')"
[ "$(status GET "/v1/plans/$id/graph?format=dot")" = 200 ]; check "graph dot" $?
check "graph dot: digraph" "$(body_has 'digraph task_graph')"
if command -v dot >/dev/null 2>&1; then
  [ "$(status GET "/v1/plans/$id/graph?format=svg")" = 200 ]; check "graph svg" $?
  check "graph svg: <svg" "$(body_has '<svg')"
fi
[ "$(status GET "/v1/plans/$id/graph?format=png")" = 400 ]; check "graph bad format 400" $?
[ "$(status GET "/v1/plans/$id/sequence?format=csv")" = 200 ]; check "sequence csv" $?
check "sequence csv header" "$(body_has 'step,robot,action,object')"
[ "$(status GET "/v1/plans/$id/sequence")" = 200 ]; check "sequence json" $?
check "sequence json rows" "$(body_has '"rows"')"
[ "$(status GET "/v1/plans/$id/urscript?robot=R1")" = 200 ]; check "urscript R1" $?
check "urscript R1: a program" "$(body_has 'def reachgraph_R1():')"
check "urscript R1: the step handshake" "$(body_has 'reachgraph_handshake(0, 1)')"
[ "$(status GET "/v1/plans/$id/urscript?robot=R1&sync=none")" = 200 ]; check "urscript sync=none" $?
[ "$(body_has 'reachgraph_handshake')" = 1 ]; check "urscript sync=none: open-loop" $?
[ "$(status GET "/v1/plans/$id/urscript?robot=R1&sync=udp")" = 400 ]; check "urscript bad sync 400" $?
check "urscript bad sync: says so" "$(body_has 'sync must be given once')"
[ "$(status GET "/v1/plans/$id/urscript?robot=R1&sync_output=7")" = 400 ]; check "urscript bad sync_output 400" $?
[ "$(status GET "/v1/plans/$id/urscript")" = 400 ]; check "urscript without robot 400" $?
check "urscript without robot: says so" "$(body_has 'robot is required')"
[ "$(status GET "/v1/plans/$id/urscript?robot=R9")" = 400 ]; check "urscript unknown robot 400" $?
far='{"cell": "dual_ur5", "objects": [{"id": "far", "shape": {"type": "cylinder", "radius": 0.03, "height": 0.12},
  "pose": {"position": {"x": 2.5, "y": 0.0, "z": 0.06}}}], "targets": [{"object": "far"}]}'
code=$(json_post '/v1/plans?wait=30' "$far")
unsolved=$(grep -o '"id":"[0-9a-f]*"' "$work/body" | head -1 | cut -d'"' -f4)
[ "$code" = 201 ]; check "an unsolvable plan succeeds" $? "got $code"
[ "$(status GET "/v1/plans/$unsolved/urscript?robot=R1")" = 409 ]; check "urscript of an unsolved plan 409" $?
check "urscript of an unsolved plan: says so" "$(body_has 'not solved')"
code=$(curl -s --max-time 30 -o "$work/body" -D "$work/headers" -w "%{http_code}" -X POST --data "" "http://127.0.0.1:$port/v1/plans/$id")
[ "$code" = 405 ]; check "wrong method 405" $? "got $code"
grep -qi '^Allow: DELETE, GET' "$work/headers"; check "405 names what is allowed" $?
[ "$(status GET /v1/plans?limit=5)" = 200 ]; check "list" $?
check "list holds the job" "$(body_has "$id")"
[ "$(status GET /v1/plans?limit=0)" = 400 ]; check "list: bad limit 400" $?
[ "$(status GET /v1/plans/0123456789abcdef0123456789abcdef)" = 404 ]; check "unknown job 404" $?
[ "$(status GET /v1/plans/not-an-id)" = 404 ]; check "malformed id 404" $?
[ "$(status GET "/v1/plans/$id?wait=99")" = 400 ]; check "bad wait 400" $?

code=$(json_post /v1/plans "@$examples/experiment2.json" -H 'Prefer: wait=0')
[ "$code" = 202 ] || [ "$code" = 201 ]; check "submit without waiting: 202" $? "got $code"
second=$(grep -o '"id":"[0-9a-f]*"' "$work/body" | head -1 | cut -d'"' -f4)
[ "$(status GET "/v1/plans/$second" -H 'Prefer: wait=30')" = 200 ]; check "prefer wait" $?
grep -q 'succeeded' "$work/body"; check "prefer wait: finished" $?

[ "$(json_post /v1/validate "@$examples/experiment1.json")" = 200 ]; check "validate ok" $?
[ "$(json_post /v1/validate '{}')" = 422 ]; check "validate {}: 422" $?
check "validate {}: /cell named" "$(body_has '"/cell"')"
[ "$(json_post /v1/plans '{"cell": "dual_ur5",')" = 400 ]; check "malformed JSON 400" $?
[ "$(json_post /v1/plans '{"a": NaN}')" = 400 ]; check "NaN 400" $?
[ "$(json_post /v1/plans '{"a": 1, "a": 2}')" = 400 ]; check "duplicate member 400" $?
[ "$(json_post /v1/plans '{"cell": "dual_ur5", "objects": [], "targets": [], "optoins": {}}')" = 422 ]
check "unknown member 422" $?
check "unknown member named" "$(body_has '/optoins')"
[ "$(status POST /v1/plans -H 'Content-Type: text/plain' --data-binary '{}')" = 415 ]; check "not JSON 415" $?
cylinder='{"type": "cylinder", "radius": 0.03, "height": 0.12}'
at='{"position": {"x": 0.5, "y": 0, "z": 0.06}}'
bad_inputs=(
  "wrong type|{\"cell\": 7, \"objects\": [], \"targets\": [{\"object\": \"A\"}]}|/cell"
  "negative size|{\"cell\": \"dual_ur5\", \"objects\": [{\"id\": \"A\", \"shape\": {\"type\": \"cylinder\", \"radius\": -1, \"height\": 0.1}, \"pose\": $at}], \"targets\": [{\"object\": \"A\"}]}|/objects/0/shape/radius"
  "duplicate ids|{\"cell\": \"dual_ur5\", \"objects\": [{\"id\": \"A\", \"shape\": $cylinder, \"pose\": $at}, {\"id\": \"A\", \"shape\": $cylinder, \"pose\": $at}], \"targets\": [{\"object\": \"A\"}]}|/objects/1/id"
  "unknown target|{\"cell\": \"dual_ur5\", \"objects\": [{\"id\": \"A\", \"shape\": $cylinder, \"pose\": $at}], \"targets\": [{\"object\": \"B\"}]}|/targets/0/object"
  "infinity|{\"cell\": \"dual_ur5\", \"objects\": [{\"id\": \"A\", \"shape\": {\"type\": \"sphere\", \"radius\": 1e999}, \"pose\": $at}], \"targets\": [{\"object\": \"A\"}]}|invalid-json"
  "mesh that is not a mesh|{\"cell\": \"dual_ur5\", \"objects\": [{\"id\": \"A\", \"shape\": {\"type\": \"mesh\", \"format\": \"stl\", \"data_base64\": \"bm90IGEgbWVzaA==\"}, \"pose\": $at}], \"targets\": [{\"object\": \"A\"}]}|/objects/0/shape/data_base64"
  "URDF that does not parse|{\"cell\": {\"robots\": [{\"name\": \"a\", \"urdf\": \"<robot\", \"base_link\": \"b\", \"tip_link\": \"t\", \"base_pose\": $at, \"home\": [0]}, {\"name\": \"b\", \"urdf\": \"<robot\", \"base_link\": \"b\", \"tip_link\": \"t\", \"base_pose\": $at, \"home\": [0]}]}, \"objects\": [{\"id\": \"A\", \"shape\": $cylinder, \"pose\": $at}], \"targets\": [{\"object\": \"A\"}]}|/cell/robots/0/urdf"
)
for entry in "${bad_inputs[@]}"; do
  IFS='|' read -r name body pointer <<<"$entry"
  code=$(json_post /v1/plans "$body")
  [ "${code:0:1}" = 4 ]; check "bad input, $name: 4xx" $? "got $code"
  check "bad input, $name: names $pointer" "$(body_has "$pointer")"
done
[ "$(status GET /healthz)" = 200 ]; check "still serving after bad input" $?
[ "$(json_post /v1/plans '{}' -H 'Content-Encoding: gzip')" = 415 ]; check "Content-Encoding 415" $?
[ "$(json_post /v1/plans '{}' -H 'Transfer-Encoding: chunked')" = 400 ]; check "chunked 400" $?
head -c 300000 /dev/zero | tr '\0' ' ' >"$work/big.json"
[ "$(json_post /v1/plans "@$work/big.json")" = 413 ]; check "over the limit 413" $?
# A POST without Content-Length, written by hand.
exec 3<>"/dev/tcp/127.0.0.1/$port"
printf 'POST /v1/plans HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nConnection: close\r\n\r\n' >&3
IFS= read -r -t 30 reply <&3 || reply=timeout
exec 3>&-
[[ "$reply" == *411* ]]; check "no Content-Length 411" $? "$reply"

# Idempotency: the same key and body give the same job; another body is a 422.
json_post /v1/plans "@$examples/experiment1.json" -H 'Idempotency-Key: smoke-1' >/dev/null
first_id=$(grep -o '"id":"[0-9a-f]*"' "$work/body" | head -1 | cut -d'"' -f4)
json_post /v1/plans "@$examples/experiment1.json" -H 'Idempotency-Key: smoke-1' >/dev/null
again_id=$(grep -o '"id":"[0-9a-f]*"' "$work/body" | head -1 | cut -d'"' -f4)
[ -n "$first_id" ] && [ "$first_id" = "$again_id" ]; check "idempotent resubmit" $?
[ "$(json_post /v1/plans "@$examples/experiment2.json" -H 'Idempotency-Key: smoke-1')" = 422 ]
check "idempotency key with another body 422" $?

[ "$(status GET /v1/cells)" = 200 ]; check cells $?
[ "$(status GET /v1/cells/dual_ur5)" = 200 ]; check "cell" $?
check "cell has its URDF" "$(body_has 'robot name')"
[ "$(status GET /v1/cells/nope)" = 404 ]; check "unknown cell 404" $?
[ "$(status GET /metrics)" = 200 ]; check metrics $?
check "metrics: jobs by status" "$(body_has 'reachgraph_jobs{status="succeeded"}')"
check "metrics: requests by route template" "$(body_has 'reachgraph_http_requests_total{route="/v1/plans/{id}",status="200"}')"
check "metrics: planning-time histogram" "$(body_has 'reachgraph_planning_seconds_bucket{le="+Inf"}')"
check "metrics: kinematics answers kept across requests" "$(body_has 'reachgraph_kinematics_cache_questions_total{outcome="hit"}')"
if grep -q 'route="/v1/plans/[0-9a-f]' "$work/body"; then check "metrics: no job id as a label" 1; else check "metrics: no job id as a label" 0; fi

# 50 submissions from 5 clients at once (retrying on 429 as told): all
# finish, none lost, each the same sequence as the command line gives for
# the same request and seed.
"$cli" plan "$examples/experiment1.json" --format csv >"$work/cli.csv"
for client in 1 2 3 4 5; do
  (
    for n in $(seq 1 10); do
      # A client that honours 429: wait and send again (bounded).
      for _ in $(seq 1 300); do
        job=$(curl -s --max-time 30 -X POST -H 'Content-Type: application/json' --data-binary "@$examples/experiment1.json" \
          "http://127.0.0.1:$port/v1/plans" | grep -o '"id":"[0-9a-f]*"' | head -1 | cut -d'"' -f4)
        [ -n "$job" ] && break
        sleep 0.1
      done
      echo "$job"
    done
  ) >"$work/ids-$client" &
done
wait
cat "$work"/ids-* >"$work/ids"
[ "$(wc -l <"$work/ids")" = 50 ]; check "50 concurrent submissions accepted" $? "$(wc -l <"$work/ids")"
same=0
while read -r job; do
  status GET "/v1/plans/$job?wait=60" >/dev/null
  grep -q '"status":"succeeded"' "$work/body" || same=1
  status GET "/v1/plans/$job/sequence?format=csv" >/dev/null
  cmp -s "$work/body" "$work/cli.csv" || same=1
done <"$work/ids"
check "50 jobs succeeded with the CLI's sequence" $same

# kill -9 while jobs run; a restart on the same database finishes them all.
ids=()
for _ in 1 2 3 4; do
  json_post /v1/plans "@$examples/clutter25.json" >/dev/null
  ids+=("$(grep -o '"id":"[0-9a-f]*"' "$work/body" | head -1 | cut -d'"' -f4)")
done
kill -9 "${pids[0]}"
for _ in $(seq 1 200); do kill -0 "${pids[0]}" 2>/dev/null || break; sleep 0.05; done
if kill -0 "${pids[0]}" 2>/dev/null; then echo "the server outlived kill -9 for 10 s"; exit 1; fi
start restarted --db "$work/jobs.db" --workers 2
all_final=0
for job in "${ids[@]}"; do
  code=$(status GET "/v1/plans/$job?wait=60")
  if [ "$code" != 200 ] || grep -q '"status":"queued"\|"status":"running"' "$work/body"; then all_final=1; fi
done
check "every job accepted before kill -9 reaches a final state" $all_final

# A full queue: 429 with Retry-After, and health checks still answer.
start small --db "$work/small.db" --workers 1 --queue-size 1
refused=1
for _ in 1 2 3 4 5 6; do
  code=$(curl -s --max-time 30 -o "$work/body" -D "$work/headers" -w '%{http_code}' -X POST -H 'Content-Type: application/json' \
    --data-binary "@$examples/clutter25.json" "http://127.0.0.1:$port/v1/plans")
  if [ "$code" = 429 ]; then refused=0; break; fi
done
check "queue full: 429" $refused
grep -qi '^Retry-After:' "$work/headers"; check "429 carries Retry-After" $?
[ "$(status GET /healthz)" = 200 ]; check "healthz while full" $?

# With an API key, /v1/ needs it; the probes stay open.
start keyed --db "$work/keyed.db" --api-key s3cret
[ "$(status GET /v1/cells)" = 401 ]; check "no key 401" $?
[ "$(status GET /v1/cells -H 'Authorization: Bearer wrong')" = 401 ]; check "wrong key 401" $?
[ "$(status GET /v1/cells -H 'Authorization: Bearer s3cret')" = 200 ]; check "right key 200" $?
[ "$(status GET /healthz)" = 200 ]; check "probes open" $?

echo "smoke: $passed passed, $failed failed"
[ "$failed" = 0 ]
