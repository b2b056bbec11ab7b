#!/usr/bin/env bash
# Start a throw-away PostgreSQL 15 server for the test suite and print its URL on stdout:
#   export QUADLAB_TEST_POSTGRES_URL=$(bash scripts/ci-postgres.sh)
# Data directory under /tmp, port 54329 (PGPORT_QUADLAB overrides), trust auth on 127.0.0.1 only.
# Idempotent: a server already answering on the port is reused (the database is recreated).
# Stop it with: bash scripts/ci-postgres.sh stop
set -euo pipefail

PORT="${PGPORT_QUADLAB:-54329}"
DB=quadlab_test
DATA="${PGDATA_QUADLAB:-/tmp/quadlab-pg-$PORT}"
LOG="$DATA.log"
BIN=/usr/lib/postgresql/15/bin
URL="postgresql+psycopg://postgres@127.0.0.1:$PORT/$DB"

log() { echo "ci-postgres: $*" >&2; }

as_postgres() {
  if [ "$(id -un)" = postgres ]; then "$@"
  elif [ "$(id -u)" = 0 ]; then
    if command -v runuser >/dev/null; then runuser -u postgres -- "$@"; else su postgres -s /bin/sh -c "$(printf '%q ' "$@")"; fi
  else "$@"  # an unprivileged user runs the server as itself
  fi
}

if [ "${1:-}" = stop ]; then
  [ -d "$DATA" ] && as_postgres "$BIN/pg_ctl" -D "$DATA" -m fast stop >&2 || true
  exit 0
fi

if [ ! -x "$BIN/initdb" ]; then
  log "PostgreSQL 15 binaries missing; installing the Debian package"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >&2 && apt-get install -y -qq postgresql >&2
  [ -x "$BIN/initdb" ] || BIN=$(ls -d /usr/lib/postgresql/*/bin | sort -V | tail -1)
fi

if [ "$(id -u)" = 0 ] && ! id postgres >/dev/null 2>&1; then
  useradd --system --home-dir /var/lib/postgresql --shell /bin/sh postgres
fi

if ! "$BIN/pg_isready" -q -h 127.0.0.1 -p "$PORT"; then
  if [ ! -s "$DATA/PG_VERSION" ]; then
    rm -rf "$DATA"
    mkdir -p "$DATA"
    [ "$(id -u)" = 0 ] && chown postgres: "$DATA"
    chmod 700 "$DATA"
    as_postgres "$BIN/initdb" -D "$DATA" -U postgres --auth=trust --encoding=UTF8 --locale=C.UTF-8 >&2 \
      || as_postgres "$BIN/initdb" -D "$DATA" -U postgres --auth=trust --encoding=UTF8 --no-locale >&2
    # only TCP on the loopback interface, trust auth there
    printf 'host all all 127.0.0.1/32 trust\n' > "$DATA/pg_hba.conf"
    [ "$(id -u)" = 0 ] && chown postgres: "$DATA/pg_hba.conf"
  fi
  touch "$LOG"; [ "$(id -u)" = 0 ] && chown postgres: "$LOG"
  as_postgres "$BIN/pg_ctl" -D "$DATA" -l "$LOG" -w -t 60 \
    -o "-c listen_addresses=127.0.0.1 -p $PORT -k /tmp -c fsync=off -c full_page_writes=off" start >&2
fi

for _ in $(seq 1 60); do
  "$BIN/pg_isready" -q -h 127.0.0.1 -p "$PORT" && break
  sleep 0.5
done
"$BIN/pg_isready" -q -h 127.0.0.1 -p "$PORT" || { log "server did not start; see $LOG"; exit 1; }

"$BIN/psql" -q -h 127.0.0.1 -p "$PORT" -U postgres -d postgres -v ON_ERROR_STOP=1 \
  -c "DROP DATABASE IF EXISTS $DB WITH (FORCE)" -c "CREATE DATABASE $DB" >&2
echo "$URL"
