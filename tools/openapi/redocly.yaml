# Redocly's recommended rules, unchanged, for the document reachgraph-server
# serves at /v1/openapi.json (scripts/openapi-lint.sh fetches it and lints
# it with this file).
extends:
  - recommended
