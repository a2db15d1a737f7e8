# Three reachgraph-server replicas on one PostgreSQL, behind nginx:
#   docker compose -f docker/compose.postgres.yaml up --build
# then http://127.0.0.1:8080/ as with one server (README: "Several replicas
# on one PostgreSQL"). Any replica answers for any job; a replica that dies
# costs its running jobs one lease (15 s) before another replica runs them.
x-replica: &replica
  build:
    context: ..
    dockerfile: docker/Dockerfile
  environment: &replica-environment
    # Password in the URL for this demo; use a secret or ~/.pgpass in earnest.
    REACHGRAPH_DB: "postgresql://reachgraph:reachgraph@postgres:5432/reachgraph"
    REACHGRAPH_WORKERS: "2"
    REACHGRAPH_QUEUE_SIZE: "64"  # jobs queued across all replicas before 429
    REACHGRAPH_LEASE_SECONDS: "15"
    REACHGRAPH_ROADMAP_DIR: "/var/lib/reachgraph/roadmaps"
    # REACHGRAPH_API_KEY: "change-me"
  depends_on:
    postgres:
      condition: service_healthy
  stop_grace_period: 30s
  restart: unless-stopped
services:
  postgres:
    image: postgres:15
    environment:
      POSTGRES_USER: reachgraph
      POSTGRES_PASSWORD: reachgraph
      POSTGRES_DB: reachgraph
    volumes:
      - reachgraph-postgres:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "reachgraph", "-d", "reachgraph"]
      interval: 5s
      timeout: 3s
      retries: 10
    restart: unless-stopped
  replica-1:
    <<: *replica
    environment:
      <<: *replica-environment
      REACHGRAPH_REPLICA_ID: "replica-1"
  replica-2:
    <<: *replica
    environment:
      <<: *replica-environment
      REACHGRAPH_REPLICA_ID: "replica-2"
  replica-3:
    <<: *replica
    environment:
      <<: *replica-environment
      REACHGRAPH_REPLICA_ID: "replica-3"
  balancer:
    image: nginx:1.25
    ports:
      - "127.0.0.1:8080:8080"
    volumes:
      - ./nginx-replicas.conf:/etc/nginx/conf.d/default.conf:ro
    depends_on:
      - replica-1
      - replica-2
      - replica-3
    restart: unless-stopped
volumes:
  reachgraph-postgres:
