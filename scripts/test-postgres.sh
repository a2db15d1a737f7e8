#!/usr/bin/env bash
# A throw-away PostgreSQL for the tests and benchmarks, from Debian's
# binaries (/usr/lib/postgresql/N/bin), in a temporary directory, on a free
# loopback port.
#
#   scripts/test-postgres.sh start DIR   # starts one; DIR/url holds its URL
#   scripts/test-postgres.sh stop DIR    # stops it and removes its files
#   scripts/test-postgres.sh restart DIR # stops and starts it on the same port
#   scripts/test-postgres.sh pause DIR   # stops the server, keeping its data
#   scripts/test-postgres.sh resume DIR  # starts it again on the same port
#
# PostgreSQL refuses to run as root: as root (here and in CI) the server runs
# as the Debian package's user `postgres` (runuser), otherwise as the caller.
# The cluster trusts local connections and skips fsync: it holds test data.
set -euo pipefail

action=${1:?usage: test-postgres.sh start|stop|restart|pause|resume DIR}
dir=${2:?usage: test-postgres.sh start|stop|restart|pause|resume DIR}

bin=${REACHGRAPH_POSTGRES_BIN:-}
if [ -z "$bin" ]; then
  bin=$(ls -d /usr/lib/postgresql/*/bin 2>/dev/null | sort -V | tail -1 || true)
fi
if [ -z "$bin" ] || [ ! -x "$bin/pg_ctl" ]; then
  echo "test-postgres: no PostgreSQL server binaries (apt-get install postgresql)" >&2
  exit 1
fi

as_server_user() {
  if [ "$(id -u)" -eq 0 ]; then
    runuser -u postgres -- "$@"
  else
    "$@"
  fi
}

port_in_use() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

start_on() {  # start_on DATA PORT
  as_server_user "$bin/pg_ctl" start -w -t 30 -D "$1" -l "$1/server.log" \
    -o "-p $2 -k $1 -c listen_addresses=127.0.0.1 -c fsync=off -c full_page_writes=off -c max_connections=200" \
    >/dev/null
}

stop() {
  [ -f "$dir/data" ] || return 0
  local data
  data=$(cat "$dir/data")
  if [ -f "$data/postmaster.pid" ]; then
    as_server_user "$bin/pg_ctl" stop -w -t 30 -D "$data" -m fast >/dev/null || true
  fi
  rm -rf "$data"
  rm -f "$dir/data" "$dir/url" "$dir/port"
}

case "$action" in
  start)
    stop
    mkdir -p "$dir"
    # The data directory's parents must be open to the server's user.
    data=$(mktemp -d /tmp/reachgraph-postgres-XXXXXX)
    chmod 700 "$data"
    if [ "$(id -u)" -eq 0 ]; then chown postgres: "$data"; fi
    echo "$data" >"$dir/data"
    as_server_user "$bin/initdb" -D "$data" -U reachgraph -A trust -E UTF8 --locale=C \
      --no-sync >"$dir/initdb.log" 2>&1 || { cat "$dir/initdb.log" >&2; exit 1; }
    for _ in $(seq 1 20); do
      port=$((20000 + RANDOM % 40000))
      port_in_use "$port" && continue
      if start_on "$data" "$port"; then
        echo "$port" >"$dir/port"
        echo "postgresql://reachgraph@127.0.0.1:$port/postgres" >"$dir/url"
        echo "test-postgres: started on port $port ($data)"
        exit 0
      fi
    done
    echo "test-postgres: could not start PostgreSQL; its log:" >&2
    cat "$data/server.log" >&2 || true
    exit 1
    ;;
  stop)
    stop
    echo "test-postgres: stopped"
    ;;
  restart)
    data=$(cat "$dir/data")
    as_server_user "$bin/pg_ctl" stop -w -t 30 -D "$data" -m fast >/dev/null
    start_on "$data" "$(cat "$dir/port")"
    ;;
  pause)
    as_server_user "$bin/pg_ctl" stop -w -t 30 -D "$(cat "$dir/data")" -m fast >/dev/null
    ;;
  resume)
    start_on "$(cat "$dir/data")" "$(cat "$dir/port")"
    ;;
  *)
    echo "usage: test-postgres.sh start|stop|restart|pause|resume DIR" >&2
    exit 2
    ;;
esac
