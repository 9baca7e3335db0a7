#!/usr/bin/env bash
# The store's benchmarks on PostgreSQL (docs/cli.md §2.2): a throwaway server (with_postgres.sh,
# durable: fsync on, as a clinic's server runs), the schema made by romscope itself, 10,000
# subjects and 100,000 exams of 12 measurements filled server-side (the same shape as the SQLite
# bench's store), then romscope_bench's *_Postgresql benchmarks.
#   tests/tools/bench_records_postgresql.sh BUILD_DIR [benchmark options...]
set -euo pipefail
if [ $# -lt 1 ]; then
  echo "usage: $0 BUILD_DIR [benchmark options...]" >&2
  exit 2
fi
build=$(cd "$1" && pwd)
shift
here=$(cd "$(dirname "$0")" && pwd)
if [ -z "${ROMSCOPE_TEST_PG:-}" ]; then
  ROMSCOPE_PG_DURABLE=1 exec "$here/with_postgres.sh" "$0" "$build" "$@"
fi

"$build/app/romscope" subject list --db "$ROMSCOPE_TEST_PG" >/dev/null  # creates the schema
psql -X -q -v ON_ERROR_STOP=1 "$ROMSCOPE_TEST_PG" <<'SQL'
BEGIN;
INSERT INTO subjects (id, notes, created_at)
  SELECT 'S' || lpad(i::text, 5, '0'), '', '2026-01-01T00:00:00Z' FROM generate_series(0, 9999) i;
INSERT INTO exams (id, subject, started_at, joint, side, protocol, measurement_count, ended_at,
                   examiner, device_model, device_serial, device_firmware, software_version,
                   calibration_sha256, notes, carriers_json, calibration_json)
  SELECT i + 1, 'S' || lpad((i % 10000)::text, 5, '0'),
         format('2026-%s-%sT%s:%s:00Z', lpad((1 + i / 10000)::text, 2, '0'),
                lpad((1 + i % 28)::text, 2, '0'), lpad((8 + i % 10)::text, 2, '0'),
                lpad((i % 60)::text, 2, '0')),
         CASE WHEN (i / 10000) % 2 = 1 THEN 'knee' ELSE 'elbow' END, 'left', 'bilateral', 12,
         '', '', '', '', '', '', '', '', '', '{}'
  FROM generate_series(0, 99999) i;
SELECT setval(pg_get_serial_sequence('exams', 'id'), 100000);
INSERT INTO measurements (exam_id, side, direction, mode, trial, min_deg, max_deg, rom_deg, sd_deg)
  SELECT i + 1, CASE WHEN k < 6 THEN 'left' ELSE 'right' END,
         CASE WHEN k % 6 < 3 THEN 'flexion' ELSE 'extension' END, 'active', 1 + k % 3, 0,
         100.0 + (i * 12 + k) % 17, 100.0 + (i * 12 + k) % 17, 1.5
  FROM generate_series(0, 99999) i, generate_series(0, 11) k;
COMMIT;
VACUUM ANALYZE subjects, exams, measurements;
SQL
ROMSCOPE_BENCH_PG="$ROMSCOPE_TEST_PG" "$build/tests/bench/romscope_bench" \
  --benchmark_filter=Postgresql "$@"
