#!/usr/bin/env bash
# End-to-end checks of the ribcat command line: usage, exit codes, stdin/stdout, -o, formats.
#   tests/tools/ribcat.sh BIN_DIR SOURCE_DIR
set -u
bin=$1
src=$2
ribcat=$bin/ribcat
source "$(dirname "${BASH_SOURCE[0]}")/check.bash"

"$ribcat" --help >"$tmp/help" 2>&1
check "--help exits 0" test $? -eq 0
check "--help describes the options" grep -q -- "--binary" "$tmp/help"

"$ribcat" --no-such-option >/dev/null 2>"$tmp/err"
check "unknown option exits 2" test $? -eq 2
"$ribcat" --ascii --binary /dev/null >/dev/null 2>&1
check "--ascii with --binary exits 2" test $? -eq 2

printf 'Sphere 1 -1 1 360 "uniform float Kd" .5\n' | "$ribcat" >"$tmp/out" 2>"$tmp/err"
check "stdin to stdout exits 0" test $? -eq 0
check "stdin is converted" grep -q 'Sphere 1 -1 1 360 "uniform float Kd" \[0.5\]' "$tmp/out"

scene=$src/tests/data/mesh_heightfield.rib
"$ribcat" --binary -o "$tmp/bin.rib" "$scene"
check "-o --binary exits 0" test $? -eq 0
check "-o leaves no temporary file" test "$(ls "$tmp" | grep -c tmp)" -eq 0
"$ribcat" "$tmp/bin.rib" >"$tmp/a2.rib"
"$ribcat" "$scene" >"$tmp/a1.rib"
check "binary reads back to the same ASCII" cmp -s "$tmp/a1.rib" "$tmp/a2.rib"
check "binary is smaller" test "$(stat -c %s "$tmp/bin.rib")" -lt "$(stat -c %s "$tmp/a1.rib")"

"$ribcat" --gzip "$scene" >"$tmp/g.rib.gz"
check "gzip output has the gzip magic" test "$(head -c 2 "$tmp/g.rib.gz" | od -An -tx1 | tr -d ' ')" = "1f8b"
"$ribcat" - <"$tmp/g.rib.gz" >"$tmp/a3.rib"
check "gzip on stdin reads back" cmp -s "$tmp/a1.rib" "$tmp/a3.rib"
RIFORMAT=binary "$ribcat" "$scene" >"$tmp/env.rib"
check "RIFORMAT=binary selects binary" cmp -s "$tmp/env.rib" "$tmp/bin.rib"

printf 'WorldBegin\nSphere 1 -1 1\nSphere 1 -1 1 360\nWorldEnd\n' >"$tmp/bad.rib"
"$ribcat" "$tmp/bad.rib" >"$tmp/out" 2>"$tmp/err"
check "a data error exits 1" test $? -eq 1
check "the error names file:line:column and the request" grep -q "bad.rib:3:1: error: Sphere: expected 4 numbers, got 3" "$tmp/err"
check "the next request is still written" grep -q "Sphere 1 -1 1 360" "$tmp/out"

"$ribcat" "$tmp/missing.rib" >/dev/null 2>"$tmp/err"
check "a missing file exits 1" test $? -eq 1
check "a missing file is named" grep -q "missing.rib" "$tmp/err"

printf 'Declare "foo" "uniform float"\n' >"$tmp/one.rib"
printf 'Surface "s" "foo" 1\n' >"$tmp/two.rib"
"$ribcat" "$tmp/one.rib" "$tmp/two.rib" >"$tmp/out" 2>"$tmp/err"
check "inputs are one stream (Declare carries over)" test $? -eq 0
check "both inputs are written" test "$(wc -l <"$tmp/out")" -eq 2

"$ribcat" -o /dev/null "$scene"
check "-o /dev/null writes to the device" test -c /dev/null

summary
