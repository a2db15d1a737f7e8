# docker compose -f docker/compose.yaml up --build
services:
  reachgraph:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    ports:
      - "127.0.0.1:8080:8080"
    environment:
      REACHGRAPH_WORKERS: "2"
      REACHGRAPH_QUEUE_SIZE: "64"
      # REACHGRAPH_API_KEY: "change-me"
    volumes:
      - reachgraph-data:/var/lib/reachgraph
    stop_grace_period: 30s
    restart: unless-stopped
volumes:
  reachgraph-data:
