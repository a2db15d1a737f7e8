#!/usr/bin/env bash
# Usage: replicas_test.sh REACHGRAPH_SERVER SOURCE_DIR
# Three reachgraph-server replicas on one PostgreSQL (started here, from
# scripts/test-postgres.sh), four clients submitting 200 jobs with
# idempotency keys and retries. Meanwhile one replica is killed with
# SIGKILL while it plans, another is restarted, a job is cancelled through
# a replica that does not run it, and the database itself is stopped and
# started again (the replicas answer 503 meanwhile, /readyz fails, then they
# go on by themselves). At the end: every acknowledged job is in one final
# state, no key maps to two jobs, each succeeded job's outcome was stored
# once, and the cancel held.
set -uo pipefail
SERVER=$1
ROOT=$2
WORK=$(mktemp -d /tmp/reachgraph-replicas-XXXXXX)
REPLICAS=3
# shellcheck source=replica_lib.sh
source "$ROOT/tests/replicas/replica_lib.sh"
clean_up_on_exit
failures=0
check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; failures=$((failures + 1)); fi
}
started=$(date +%s)

db_start
for i in 0 1 2; do replica_start "$i" --workers 1 --lease-seconds 1 || exit 1; done

clients=()
for c in 0 1 2 3; do
  client "$c" 50 &
  clients+=($!)
done

# A job cancelled through replica 2, whichever replica took it.
cancel_body=$(job_body 7777777)
cancel_id=$(curl -s -X POST -H 'Content-Type: application/json' -H 'Idempotency-Key: cancel-me' \
  --data-binary "$cancel_body" "http://127.0.0.1:$(cat "$WORK/port.0")/v1/plans" | jq -r .id)
cancel_code=$(curl -s -o /dev/null -w '%{http_code}' -X DELETE \
  "http://127.0.0.1:$(cat "$WORK/port.2")/v1/plans/$cancel_id")
check "DELETE through another replica: 200" [ "$cancel_code" = 200 ]

# SIGKILL replica 0 while it plans, once the replicas have done some work:
# a job it started and never stored is then another replica's to run.
orphans=""
for round in $(seq 1 10); do
  for _ in $(seq 1 600); do
    done_jobs=$(replica_logs | grep -c 'stored: lease' || true)
    [ "$done_jobs" -ge 30 ] && [ "$(replica_running 0)" = 1 ] && break
    sleep 0.02
  done
  replica_kill 0
  log=$(tail -1 "$WORK/logs.0")
  orphans=$(grep -o 'job [0-9a-f]* started' "$log" | awk '{print $2}' | while read -r id; do
    [ "$id" = "$cancel_id" ] && continue  # cancelled, not orphaned
    grep -q "job $id [a-z]* stored\|job $id outcome dropped" "$log" || echo "$id"
  done)
  replica_start 0 --workers 1 --lease-seconds 1 || exit 1
  [ -n "$orphans" ] && break
done
check "replica 0 was killed while it planned a job (round $round)" [ -n "$orphans" ]

# Restart replica 1 (SIGTERM: its running job goes back to the queue).
replica_stop 1
replica_start 1 --workers 1 --lease-seconds 1 || exit 1

# The database goes away for a moment.
"$ROOT/scripts/test-postgres.sh" pause "$WORK/pg"
ready_code=$(curl -s -o /dev/null -w '%{http_code}' -m 5 "http://127.0.0.1:$(cat "$WORK/port.2")/readyz")
submit_code=$(curl -s -o /dev/null -w '%{http_code}' -m 5 -X POST -H 'Content-Type: application/json' \
  --data-binary "$cancel_body" "http://127.0.0.1:$(cat "$WORK/port.2")/v1/plans")
sleep 1
"$ROOT/scripts/test-postgres.sh" resume "$WORK/pg"
check "/readyz while the database is away: 503" [ "$ready_code" = 503 ]
check "POST while the database is away: 503" [ "$submit_code" = 503 ]
back=0
for _ in $(seq 1 100); do
  if [ "$(curl -s -o /dev/null -w '%{http_code}' -m 2 "http://127.0.0.1:$(cat "$WORK/port.2")/readyz")" = 200 ]; then
    back=1
    break
  fi
  sleep 0.1
done
check "/readyz once the database is back: 200" [ "$back" = 1 ]

for pid in "${clients[@]}"; do wait "$pid"; done
check "all jobs final within 60 s" drain 60

result=$(tally)
echo "$result"
acked=$(awk '{print $1}' "$WORK/acks.all" | sort -u | wc -l)
check "every one of the 200 keys acknowledged" [ "$acked" = 200 ]
check "no acknowledged job lost, none duplicated, one stored outcome per success" \
  [ "$result" = "lost=0 duplicated=0 results=0" ]
check "every acknowledged job succeeded" \
  [ "$(sql "SELECT COUNT(*) FROM reachgraph_jobs WHERE status = 'succeeded' AND idempotency_key LIKE 'c%'")" = 200 ]
check "the database holds no job but those acknowledged" \
  [ "$(sql "SELECT COUNT(*) FROM reachgraph_jobs WHERE idempotency_key NOT LIKE 'c%' AND idempotency_key <> 'cancel-me'")" = 0 ]
check "the cancel held" [ "$(sql "SELECT status FROM reachgraph_jobs WHERE id = '$cancel_id'")" = cancelled ]
check "the cancelled job's outcome was never stored" \
  [ "$(replica_logs | grep -c "job $cancel_id [a-z]* stored" || true)" = 0 ]
for id in $orphans; do
  state=$(sql "SELECT status || ' attempts=' || attempts FROM reachgraph_jobs WHERE id = '$id'")
  # (attempts=1 when the kill came between its commit and its log line)
  check "job $id, orphaned by the kill, succeeded ($state)" [ "${state%% *}" = succeeded ]
done
echo "replicas test: $(($(date +%s) - started)) s"
if [ "$failures" -ne 0 ]; then
  echo "--- replica logs (tail)"
  replica_logs | tail -40
  exit 1
fi
