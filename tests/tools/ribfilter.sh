#!/usr/bin/env bash
# End-to-end checks of the ribfilter command line: usage, exit codes, --expand, --check,
# --remove, --strip-comments, stdin/stdout, -o.
#   tests/tools/ribfilter.sh BIN_DIR SOURCE_DIR
set -u
bin=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
ribfilter=$bin/ribfilter
ribcat=$bin/ribcat
data=$src/tests/data/filters
source "$(dirname "${BASH_SOURCE[0]}")/check.bash"

"$ribfilter" --help >"$tmp/help" 2>&1
check "--help exits 0" test $? -eq 0
check "--help describes --expand" grep -q -- "--expand" "$tmp/help"

"$ribfilter" --no-such-option >/dev/null 2>"$tmp/err"
check "unknown option exits 2" test $? -eq 2
"$ribfilter" --ascii --binary /dev/null >/dev/null 2>&1
check "--ascii with --binary exits 2" test $? -eq 2
"$ribfilter" --remove Sphere,sphere /dev/null >/dev/null 2>"$tmp/err"
check "--remove of an unknown request exits 2" test $? -eq 2
check "the unknown request is named" grep -q '"sphere"' "$tmp/err"

# --expand gives the hand-expanded file.
"$ribfilter" --expand "$data/nested_top.rib" >"$tmp/expanded.rib" 2>"$tmp/err"
check "--expand of nested archives exits 0" test $? -eq 0
"$ribcat" "$data/expected/nested_expanded.rib" >"$tmp/hand.rib"
check "--expand equals the hand-expanded file" cmp -s "$tmp/expanded.rib" "$tmp/hand.rib"
"$ribfilter" "$data/nested_top.rib" >"$tmp/plain.rib"
check "without --expand ReadArchive stays" grep -q 'ReadArchive "nested_1.rib"' "$tmp/plain.rib"

"$ribfilter" --expand "$data/include.rib" >"$tmp/out" 2>"$tmp/err"
check "--expand consumes ##Include" test "$(grep -c '##Include' "$tmp/out")" -eq 0
check "--expand inserts the included file" grep -q "Disk 0 1 360" "$tmp/out"
check "other hints are kept" grep -q "##RenderMan RIB-Structure 1.1" "$tmp/out"

"$ribfilter" --expand "$data/cycle_a.rib" >"$tmp/out" 2>"$tmp/err"
check "a cycle exits 1" test $? -eq 1
check "the cycle names the chain" grep -q "archive cycle .*cycle_a.rib -> .*cycle_b.rib -> .*cycle_a.rib" "$tmp/err"
check "the archive chain is printed" grep -q "^In archive read from .*cycle_a.rib:2:1:" "$tmp/err"

"$ribfilter" --expand "$data/missing.rib" >"$tmp/out" 2>"$tmp/err"
check "a missing archive exits 1" test $? -eq 1
check "the missing archive is named" grep -q 'missing.rib:2:1: error: ReadArchive: archive "no_such_archive.rib" not found' "$tmp/err"
check "parsing goes on after a missing archive" grep -q "Sphere 1 -1 1 360" "$tmp/out"

(cd "$data" && "$ribfilter" --expand searchpath.rib) >"$tmp/out" 2>"$tmp/err"
check "searchpath.rib expands cleanly" test $? -eq 0
check "Option searchpath archive with & is followed" test "$(grep -c -e 'Sphere 3' -e 'Disk 0 3' "$tmp/out")" -eq 2
"$ribfilter" --expand -I "$data/lib" - <<<'ReadArchive "from_lib.rib"' >"$tmp/out" 2>"$tmp/err"
check "-I adds to the search path" grep -q "Sphere 3 -3 3 360" "$tmp/out"

"$ribfilter" --expand "$data/delayed.rib" >"$tmp/out"
check "DelayedReadArchive is left alone by --expand" grep -q "DelayedReadArchive" "$tmp/out"
"$ribfilter" --expand --expand-delayed "$data/delayed.rib" >"$tmp/out"
check "--expand-delayed replaces it" test "$(grep -c -e DelayedReadArchive -e 'Disk 0 1 360' "$tmp/out")" -eq 1

"$ribfilter" --expand "$data/gzip_top.rib" >"$tmp/out" 2>"$tmp/err"
check "a gzip archive is expanded" grep -q "Sphere 2 -2 2 360" "$tmp/out"

# --check: no output, exit status, file:line messages.
"$ribfilter" --check "$data/good_scene.rib" >"$tmp/out" 2>"$tmp/err"
check "--check of a good scene exits 0" test $? -eq 0
check "--check writes nothing" test ! -s "$tmp/out"
"$ribfilter" --check "$data/bad_scopes.rib" >"$tmp/out" 2>"$tmp/err"
check "--check of a bad scene exits 1" test $? -eq 1
check "--check names file:line" grep -q "bad_scopes.rib:3:1: error: Sphere:" "$tmp/err"
check "--check writes nothing on errors" test ! -s "$tmp/out"
"$ribfilter" "$data/bad_scopes.rib" >/dev/null 2>&1
check "without --check an archive fragment is fine" test $? -eq 0
printf 'WorldBegin\nSphere 1 -1\nWorldEnd\n' | "$ribfilter" --check >/dev/null 2>"$tmp/err"
check "--check reports parser errors" test $? -eq 1
check "--check names <stdin>:line" grep -q "<stdin>:[0-9]*:[0-9]*: error: Sphere" "$tmp/err"

"$ribfilter" --check --expand "$data/nested_top.rib" >"$tmp/out" 2>"$tmp/err"
check "--check --expand of good archives exits 0" test $? -eq 0
"$ribfilter" --check --expand "$data/missing_nested.rib" >"$tmp/out" 2>"$tmp/err"
check "--check --expand of a missing archive exits 1" test $? -eq 1
check "--check --expand prints the chain" grep -q "^In archive read from .*missing_nested.rib:1:1:" "$tmp/err"

# Editing.
"$ribfilter" --remove Surface,Disk --remove Cone "$data/comments.rib" >"$tmp/out"
check "--remove exits 0" test $? -eq 0
check "--remove drops the request" test "$(grep -c Surface "$tmp/out")" -eq 0
check "--remove keeps the rest" grep -q "Sphere 1 -1 1 360" "$tmp/out"
"$ribfilter" --strip-comments "$data/comments.rib" >"$tmp/out"
check "--strip-comments drops comments" test "$(grep -c '^ *# ' "$tmp/out")" -eq 0
check "--strip-comments keeps hints" grep -q "^##RenderMan" "$tmp/out"
"$ribfilter" --strip-comments --strip-hints "$data/comments.rib" >"$tmp/out"
check "--strip-hints drops hints" test "$(grep -c '#' "$tmp/out")" -eq 0

# stdin/stdout, -o, formats.
"$ribfilter" <"$data/comments.rib" >"$tmp/out"
"$ribcat" "$data/comments.rib" >"$tmp/cat"
check "stdin to stdout is like ribcat" cmp -s "$tmp/out" "$tmp/cat"
"$ribfilter" --expand --binary --gzip -o "$tmp/out.rib.gz" "$data/nested_top.rib"
check "-o --binary --gzip exits 0" test $? -eq 0
check "-o leaves no temporary file" test "$(ls "$tmp" | grep -c tmp)" -eq 0
check "gzip output has the gzip magic" test "$(head -c 2 "$tmp/out.rib.gz" | od -An -tx1 | tr -d ' ')" = "1f8b"
"$ribcat" "$tmp/out.rib.gz" >"$tmp/back.rib"
check "binary gzip output reads back" cmp -s "$tmp/back.rib" "$tmp/hand.rib"

multi=$src/../shared/scenes/seed/31_multiframe_square.rib
"$ribfilter" --frames 2 "$multi" >"$tmp/f2.rib" 2>"$tmp/err"
check "--frames exits 0" test $? -eq 0
check "--frames keeps the selected frame" grep -q "FrameBegin 2" "$tmp/f2.rib"
check "--frames drops the others" test "$(grep -c FrameBegin "$tmp/f2.rib")" -eq 1
"$ribfilter" --frames 1-x "$multi" >/dev/null 2>&1
check "a bad --frames list exits 2" test $? -eq 2

summary
