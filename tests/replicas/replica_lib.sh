# Sourced by tests/replicas/replicas_test.sh and bench/replica_bench.sh:
# a PostgreSQL of their own, reachgraph-server replicas on it, clients that
# submit with idempotency keys and retry, and the checks of what the
# database holds at the end. Needs: SERVER (the binary), WORK (a directory),
# ROOT (the source tree).

# shellcheck source=../../scripts/lib/listening_port.sh
source "$ROOT/scripts/lib/listening_port.sh"

# On exit, however it comes: every replica killed, the database stopped,
# WORK removed.
clean_up_on_exit() {
  trap 'for i in 0 1 2; do replica_kill "$i"; done; db_stop; rm -rf "$WORK"' EXIT
  trap "exit 1" INT TERM
}

db_start() {
  "$ROOT/scripts/test-postgres.sh" start "$WORK/pg" >/dev/null
  DB_URL=$(sed 's|/postgres$|/reachgraph|' "$WORK/pg/url")
  psql -q "$(cat "$WORK/pg/url")" -c "CREATE DATABASE reachgraph" >/dev/null
}
db_stop() { "$ROOT/scripts/test-postgres.sh" stop "$WORK/pg" >/dev/null 2>&1 || true; }
sql() { psql -qtA "$DB_URL" -c "$1"; }

# replica_start I [FLAGS...]: replica I on a free port; its pid in
# $WORK/pid.I, its port in $WORK/port.I, its log appended to $WORK/log.I.
replica_start() {
  local i=$1
  shift
  local run="$WORK/run.$i.$RANDOM"
  "$SERVER" --db "$DB_URL" --port 0 --roadmap-dir "$WORK/roadmaps" --queue-size 10000 \
    --retention 100000 --shutdown-grace 1 "$@" >"$run" 2>&1 &
  local pid=$!
  local port
  port=$(listening_port "$run" "$pid" 400) || {
    echo "replica $i did not start:"
    cat "$run"
    return 1
  }
  echo "$pid" >"$WORK/pid.$i"
  echo "$port" >"$WORK/port.$i"
  echo "$run" >>"$WORK/logs.$i"
}
replica_kill() { kill -9 "$(cat "$WORK/pid.$1")" 2>/dev/null || true; wait "$(cat "$WORK/pid.$1")" 2>/dev/null || true; }
replica_stop() { kill -TERM "$(cat "$WORK/pid.$1")" 2>/dev/null || true; wait "$(cat "$WORK/pid.$1")" 2>/dev/null || true; }
replica_logs() { cat $(cat "$WORK"/logs.* 2>/dev/null) 2>/dev/null; }
replica_running() {  # jobs replica I is planning now
  curl -s -m 2 "http://127.0.0.1:$(cat "$WORK/port.$1")/metrics" |
    sed -n 's/^reachgraph_jobs_running //p'
}

# A small plan request of its own for each seed (so no kept plan answers
# it); every seventh one is experiment1, which plans for longer.
job_body() {
  local seed=$1
  if [ $((seed % 7)) -eq 0 ]; then
    jq -c ".options.seed = $seed" "$ROOT/examples/experiment1.json"
  else
    printf '{"cell":"dual_ur5","objects":[{"id":"T","shape":{"type":"cylinder","radius":0.03,"height":0.12},"pose":{"position":{"x":0.55,"y":0.0,"z":0.06}}}],"targets":[{"object":"T"}],"options":{"seed":%d}}' "$seed"
  fi
}

# client C N: submits N jobs, keys "cC-J", to the replicas in turn, retrying
# (another replica, a moment later) on anything but an acceptance; then
# submits every fifth key again, as a client that lost the answer would.
# Writes "KEY ID" for every answer that accepted a job to $WORK/acks.C.
client() {
  local c=$1 n=$2 j key body code try port
  for j in $(seq 1 "$n"); do
    key="c$c-$j"
    body=$(job_body $((c * 100000 + j)))
    for try in $(seq 1 600); do
      port=$(cat "$WORK/port.$(((c + try) % REPLICAS))" 2>/dev/null || echo 1)
      code=$(curl -s -o "$WORK/answer.$c" -w '%{http_code}' -m 10 -X POST \
        -H 'Content-Type: application/json' -H "Idempotency-Key: $key" \
        --data-binary "$body" "http://127.0.0.1:$port/v1/plans" || true)
      case $code in
        200 | 201 | 202)
          echo "$key $(jq -r .id "$WORK/answer.$c")" >>"$WORK/acks.$c"
          if [ $((j % 5)) -eq 0 ]; then
            # The same key again, on another replica: the same job.
            port=$(cat "$WORK/port.$(((c + try + 1) % REPLICAS))")
            code=$(curl -s -o "$WORK/answer.$c" -w '%{http_code}' -m 10 -X POST \
              -H 'Content-Type: application/json' -H "Idempotency-Key: $key" \
              --data-binary "$body" "http://127.0.0.1:$port/v1/plans" || true)
            case $code in 200 | 201 | 202) echo "$key $(jq -r .id "$WORK/answer.$c")" >>"$WORK/acks.$c" ;; esac
          fi
          break
          ;;
        *) sleep 0.1 ;;
      esac
    done
  done
}

# Waits up to $1 seconds for no job to be queued or running.
drain() {
  for _ in $(seq 1 $(($1 * 5))); do
    [ "$(sql "SELECT COUNT(*) FROM reachgraph_jobs WHERE status IN ('queued','running')" 2>/dev/null)" = 0 ] && return 0
    sleep 0.2
  done
  return 1
}

# Prints "lost=N duplicated=N results=N" for the acknowledged jobs:
# lost, an acknowledged id not in the database or not final; duplicated,
# a key answered with two ids or held by two jobs; results, a succeeded job
# with no result or whose outcome two workers stored (by the replicas' logs).
tally() {
  local acks="$WORK/acks.all"
  cat "$WORK"/acks.[0-9]* 2>/dev/null | sort -u >"$acks"
  sql "SELECT id || ' ' || status || ' ' || (result_json <> '') FROM reachgraph_jobs" | sort >"$WORK/jobs"
  replica_logs | grep -o 'job [0-9a-f]* succeeded stored' | sort | uniq -c | awk '{print $3, $1}' >"$WORK/stored"
  local lost duplicated results
  lost=$(awk 'NR==FNR {status[$1]=$2; next} !($2 in status) || status[$2]=="queued" || status[$2]=="running" {n++} END {print n+0}' "$WORK/jobs" "$acks")
  duplicated=$(awk '{print $1}' "$acks" | uniq -d | wc -l)
  duplicated=$((duplicated + $(sql "SELECT COUNT(*) FROM (SELECT idempotency_key FROM reachgraph_jobs WHERE idempotency_key <> '' GROUP BY idempotency_key HAVING COUNT(*) > 1) AS twice")))
  results=$(awk 'NR==FNR {stored[$1]=$2; next} $2=="succeeded" && (stored[$1] > 1 || $3 != "true") {n++} END {print n+0}' "$WORK/stored" "$WORK/jobs")
  echo "lost=$lost duplicated=$duplicated results=$results"
}
