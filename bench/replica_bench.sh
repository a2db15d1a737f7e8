#!/usr/bin/env bash
# Usage: bench/replica_bench.sh REACHGRAPH_SERVER [CYCLES] [JOBS]
# The goals of issue 18 on this machine, printed, not asserted:
#  1. lost and duplicated jobs over CYCLES (20) kill -9 cycles of one
#     replica of three under load (four clients, idempotency keys, retries);
#  2. throughput of three replicas (one worker each) against one replica
#     with three workers, over JOBS (150) plans of experiment1 (each its own
#     seed) queued in the database, after a warm-up pass of as many: jobs
#     per second from the first claim to the last outcome, by the
#     database's own timestamps.
# CYCLES=0 skips the first part.
# Starts a PostgreSQL of its own (scripts/test-postgres.sh).
set -uo pipefail
SERVER=$(realpath "$1")
CYCLES=${2:-20}
JOBS=${3:-150}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
WORK=$(mktemp -d /tmp/reachgraph-replica-bench-XXXXXX)
REPLICAS=3
# shellcheck source=../tests/replicas/replica_lib.sh
source "$ROOT/tests/replicas/replica_lib.sh"
clean_up_on_exit

db_start
# A replica's start creates the schema.
replica_start 0 --workers 1 || exit 1
replica_stop 0
if [ "$CYCLES" -gt 0 ]; then
echo "== $CYCLES kill -9 cycles of replica 0 of 3 (1 worker each, 1 s leases), 4 clients"
for i in 0 1 2; do replica_start "$i" --workers 1 --lease-seconds 1 || exit 1; done
clients=()
for c in 0 1 2 3; do
  client "$c" $((CYCLES * 8)) &
  clients+=($!)
done
killed_mid_job=0
for cycle in $(seq 1 "$CYCLES"); do
  for _ in $(seq 1 200); do
    [ "$(replica_running 0)" = 1 ] && break
    sleep 0.01
  done
  [ "$(replica_running 0)" = 1 ] && killed_mid_job=$((killed_mid_job + 1))
  replica_kill 0
  replica_start 0 --workers 1 --lease-seconds 1 || exit 1
  sleep 0.3
done
for pid in "${clients[@]}"; do wait "$pid"; done
drain 120 || echo "jobs still unfinished after 120 s"
acked=$(cat "$WORK"/acks.[0-9]* | awk '{print $1}' | sort -u | wc -l)
echo "cycles=$CYCLES killed_while_planning=$killed_mid_job acknowledged=$acked $(tally)"
for i in 0 1 2; do replica_stop "$i"; done
fi

# Throughput: the same queued jobs for each arrangement.
# queue_jobs OFFSET: JOBS plans of their own seeds (no kept plan answers them).
queue_jobs() {
  local offset=$1
  sql "DELETE FROM reachgraph_jobs" >/dev/null
  {
    for seed in $(seq 1 "$JOBS"); do
      echo "INSERT INTO reachgraph_jobs (id, status, request_json, request_digest, seed, submitted_at) VALUES (md5(random()::text), 'queued', \$body\$$(jq -c ".options.seed = $((seed + 900000))" "$ROOT/examples/experiment1.json")\$body\$, 'bench', $seed, 'bench');"
    done
  } | psql -q -v ON_ERROR_STOP=1 "$DB_URL" >/dev/null || exit 1
}
# Runs the queue dry twice with the replicas given as "COUNT WORKERS", the
# same processes: the first pass warms each process's caches (kinematics,
# contacts; roadmaps are on disk), the second is measured. Prints jobs/s.
throughput() {
  local count=$1 workers=$2 i
  queue_jobs $((count * 1000000))
  for i in $(seq 0 $((count - 1))); do replica_start "$i" --workers "$workers" || exit 1; done
  drain 600 || echo "jobs still unfinished after 600 s" >&2
  queue_jobs $((count * 1000000 + 500000))
  drain 600 || echo "jobs still unfinished after 600 s" >&2
  for i in $(seq 0 $((count - 1))); do replica_stop "$i"; done
  sql "SELECT round(COUNT(*) / EXTRACT(EPOCH FROM (max(finished_at::timestamptz) - min(started_at::timestamptz)))::numeric, 2) FROM reachgraph_jobs WHERE status = 'succeeded'"
}
echo "== throughput over $JOBS queued plans of experiment1 (a warm-up pass of as many first)"
one=$(throughput 1 3)
three=$(throughput 3 1)
echo "one replica, 3 workers: $one jobs/s"
echo "three replicas, 1 worker each: $three jobs/s"
echo "ratio three/one: $(echo "scale=3; $three / $one" | bc)"
