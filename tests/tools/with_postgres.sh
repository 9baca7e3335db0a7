#!/usr/bin/env bash
# Runs a command against a throwaway PostgreSQL server, which is always stopped and removed
# afterwards:
#   tests/tools/with_postgres.sh CMD [ARGS...]
# The server lives in a mktemp -d folder, listens on 127.0.0.1 only (a free port) and on a
# socket inside that folder, and runs as an unprivileged user (as root: postgres, else nobody).
# CMD gets ROMSCOPE_TEST_PG=postgresql://romscope_test:PASSWORD@127.0.0.1:PORT/romscope_test,
# a role with a random password that may only connect to that database and own its schema
# romscope_test (no rights on public): the least a romscope store needs.
# ROMSCOPE_PG_DURABLE=1 keeps fsync on (for benchmarks).
# Exits with CMD's status; 77 (skipped) when no PostgreSQL server is installed.
set -euo pipefail
if [ $# -lt 1 ]; then
  echo "usage: $0 CMD [ARGS...]" >&2
  exit 2
fi

bindir=$(printf '%s\n' /usr/lib/postgresql/*/bin | sort -V | tail -n 1)  # the newest
if [ ! -x "$bindir/initdb" ] && command -v initdb >/dev/null; then
  bindir=$(dirname "$(command -v initdb)")
fi
if [ -z "$bindir" ] || [ ! -x "$bindir/initdb" ] || [ ! -x "$bindir/pg_ctl" ]; then
  echo "with_postgres.sh: no PostgreSQL server (Debian: apt-get install postgresql); skipped" >&2
  exit 77
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/romscope-pg.XXXXXX")
as=()
if [ "$(id -u)" = 0 ]; then  # PostgreSQL refuses to run as root
  user=postgres
  id -u "$user" >/dev/null 2>&1 || user=nobody
  chown "$user" "$work"
  as=(runuser -u "$user" --)
fi

# shellcheck disable=SC2317  # called by the traps
stop() {
  if [ -f "$work/data/postmaster.pid" ]; then
    "${as[@]}" "$bindir/pg_ctl" -D "$work/data" -m immediate stop >/dev/null 2>&1 || true
  fi
  rm -rf "$work"
}
trap stop EXIT
trap 'exit 129' HUP
trap 'exit 130' INT
trap 'exit 143' TERM
# and should this script be killed outright (SIGKILL: no trap runs), a watchdog outside its
# process group stops the server once the script is gone
# shellcheck disable=SC2016  # expanded by the watchdog's own shell
setsid bash -c 'while kill -0 "$1" 2>/dev/null; do sleep 2; done
  [ -f "$2/data/postmaster.pid" ] && "${@:3}" -D "$2/data" -m immediate stop
  rm -rf "$2"' watchdog $$ "$work" "${as[@]}" "$bindir/pg_ctl" </dev/null >/dev/null 2>&1 &

if ! "${as[@]}" "$bindir/initdb" -D "$work/data" -U postgres --auth-local=trust \
  --auth-host=scram-sha-256 -E UTF8 --locale=C >"$work/initdb.log" 2>&1; then
  cat "$work/initdb.log" >&2
  exit 1
fi

# a free port: skip one that answers, retry when another process takes it first
# tests need no durability; ROMSCOPE_PG_DURABLE=1 (the benchmarks) keeps the server's defaults
durability="-c fsync=off -c full_page_writes=off"
if [ "${ROMSCOPE_PG_DURABLE:-}" = 1 ]; then durability=""; fi
started=""
for _ in 1 2 3 4 5 6 7 8; do
  port=$((20000 + RANDOM % 40000))
  if (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then continue; fi
  if "${as[@]}" "$bindir/pg_ctl" -D "$work/data" -l "$work/server.log" -w -t 30 \
    -o "-c listen_addresses=127.0.0.1 -p $port -k $work $durability" \
    start >/dev/null; then
    started=1
    break
  fi
done
if [ -z "$started" ]; then
  echo "with_postgres.sh: the server did not start:" >&2
  cat "$work/server.log" >&2 || true
  exit 1
fi

password=$(od -An -N12 -tx1 /dev/urandom | tr -d ' \n')
psql=("${as[@]}" "$bindir/psql" -X -q -v ON_ERROR_STOP=1 -h "$work" -p "$port" -U postgres)
"${psql[@]}" -d postgres \
  -c "CREATE ROLE romscope_test LOGIN PASSWORD '$password'" \
  -c "CREATE DATABASE romscope_test" \
  -c "REVOKE ALL ON DATABASE romscope_test FROM PUBLIC" \
  -c "GRANT CONNECT ON DATABASE romscope_test TO romscope_test"
"${psql[@]}" -d romscope_test \
  -c "REVOKE ALL ON SCHEMA public FROM PUBLIC" \
  -c "CREATE SCHEMA AUTHORIZATION romscope_test"

export ROMSCOPE_TEST_PG="postgresql://romscope_test:$password@127.0.0.1:$port/romscope_test"
# in the background so that a signal to this script is handled at once (and passed on)
"$@" &
child=$!
for signal in HUP INT TERM; do
  # shellcheck disable=SC2064  # the child's PID now
  trap "kill -$signal $child 2>/dev/null; exit 1" "$signal"
done
set +e
wait "$child"
status=$?
set -e
exit "$status"
