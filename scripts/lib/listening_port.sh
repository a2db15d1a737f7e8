# Sourced by the scripts and tests that start reachgraph-server with
# --port 0 on loopback. listening_port LOG PID TRIES prints the port the
# server says it listens on ("listening on http://127.0.0.1:PORT" in LOG),
# looking TRIES times 50 ms apart; it fails, printing nothing, when the
# server never says so or PID (when given) has exited.
listening_port() {
  local log=$1 pid=$2 tries=$3 port
  for _ in $(seq 1 "$tries"); do
    port=$(grep -o 'listening on http://127.0.0.1:[0-9]*' "$log" 2>/dev/null | head -1 |
      sed 's/.*://' || true)
    if [ -n "$port" ]; then
      echo "$port"
      return 0
    fi
    if [ -n "$pid" ] && ! kill -0 "$pid" 2>/dev/null; then return 1; fi
    sleep 0.05
  done
  return 1
}
