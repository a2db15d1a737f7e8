# reachgraph-server on Debian 12: build in one stage, run in a slim one as
# a non-root user, the job database on a volume.
#   docker build -f docker/Dockerfile -t reachgraph .
#   docker run -p 8080:8080 -v reachgraph-data:/var/lib/reachgraph reachgraph
FROM debian:12 AS build
COPY . /src
WORKDIR /src
RUN apt-get update && scripts/install-deps.sh --build-only && scripts/build.sh \
    && strip build/server/reachgraph-server build/cli/reachgraph

FROM debian:12-slim
RUN apt-get update \
    && apt-get install -y --no-install-recommends \
       libompl16 libfcl0.7 liburdfdom-model3.0 libassimp5 libcpp-httplib0.11 libsqlite3-0 libpq5 \
       libspdlog1.10 libboost-serialization1.74.0 libboost-filesystem1.74.0 graphviz ca-certificates \
    && rm -rf /var/lib/apt/lists/* \
    && useradd --system --home /var/lib/reachgraph --create-home reachgraph
COPY --from=build /src/build/server/reachgraph-server /src/build/cli/reachgraph /usr/local/bin/
USER reachgraph
VOLUME /var/lib/reachgraph
EXPOSE 8080
# Inside a container the service must listen beyond loopback; publish the
# port only where the cell network should reach it.
ENV REACHGRAPH_BIND=0.0.0.0 REACHGRAPH_PORT=8080 REACHGRAPH_DB=/var/lib/reachgraph/jobs.db
HEALTHCHECK --interval=10s --timeout=3s CMD ["/bin/sh", "-c", "exec 3<>/dev/tcp/127.0.0.1/8080 && printf 'GET /healthz HTTP/1.0\\r\\n\\r\\n' >&3 && grep -q 200 <&3"]
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/reachgraph-server"]
