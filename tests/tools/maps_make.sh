#!/usr/bin/env bash
# The two-pass maps workflow of examples/maps driven by its Makefile (issue 8): make renders the
# shadow pass, bakes the shadow map, the texture and the environment map with txmake and renders
# the beauty pass, with dependencies from `ribfilter --deps --make`; afterwards make rebuilds
# exactly what a change needs. Judged by file modification times and by the commands make runs,
# then the picture is compared with the one-file scene.rib (a "shadowmap" display instead of
# zfile + txmake --shadow), which must give the same pixels.
#   tests/tools/maps_make.sh BIN_DIR SOURCE_DIR
set -u
bin=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
source "$(dirname "${BASH_SOURCE[0]}")/check.bash"

if ! command -v make >/dev/null; then
  echo "maps_make: make is not installed" >&2
  exit 1
fi
for tool in render txmake ribfilter imgview; do
  if [[ ! -x $bin/$tool ]]; then
    echo "maps_make: $bin/$tool is not built" >&2
    exit 1
  fi
done

mk=$tmp/mk
cp -r "$src/examples/maps" "$mk"
rm -f "$mk"/*.tx "$mk"/*.shd "$mk"/*.z "$mk"/*.d "$mk"/*.tif
run_make() { (cd "$mk" && make BIN="$bin" "$@") >"$tmp/make.out" 2>"$tmp/make.err"; }
mtime() { stat -c %Y.%N "$mk/$1" 2>/dev/null || stat -c %y "$mk/$1"; }
stamp() { stat -c %y "$mk/$1"; }
ran() { grep -q -- "$1" "$tmp/make.out"; }
outputs=(key.z key.shd checker_f.tx sky.tx maps.tif)

run_make
check "the first make succeeds" test $? -eq 0
for f in "${outputs[@]}" shadow.d beauty.d; do
  check "the first make makes $f" test -s "$mk/$f"
done
"$bin/imgview" info "$mk/key.shd" >"$tmp/info" 2>&1
check "key.shd is a shadow map" grep -q 'textureformat = "Shadow"' "$tmp/info"
"$bin/imgview" info "$mk/sky.tx" >"$tmp/info" 2>&1
check "sky.tx is a lat-long environment map" grep -q 'textureformat = "LatLong Environment"' \
  "$tmp/info"
"$bin/imgview" info "$mk/maps.tif" >"$tmp/info" 2>&1
check "maps.tif is a 320x240 picture" grep -q '^.*maps.tif: 320x240, 4 channels' "$tmp/info"
check "beauty.d lists the archives and the three maps" \
  bash -c "grep -q '^maps.tif:' '$mk/beauty.d' && for f in beauty_world.rib ground.rib \
checker_f.tx sky.tx key.shd; do grep -q \"^  \$f\" '$mk/beauty.d' || exit 1; done"
check "shadow.d lists no map (the shadow pass reads none)" \
  bash -c "! grep -Eq '\\.(tx|shd)' '$mk/shadow.d'"

declare -A before
snapshot() { for f in "${outputs[@]}"; do before[$f]=$(stamp "$f"); done; }
changed() { test "$(stamp "$1")" != "${before[$1]}"; }
same() { test "$(stamp "$1")" = "${before[$1]}"; }

snapshot
(cd "$mk" && make -q BIN="$bin")
check "make -q: everything is up to date after the first make" test $? -eq 0
sleep 1.1
run_make
check "a second make runs no command" bash -c "! grep -Eq 'render|txmake|ribfilter' '$tmp/make.out'"
for f in "${outputs[@]}"; do check "a second make leaves $f alone" same "$f"; done

# Touching the texture's source: the texture and the beauty pass only.
sleep 1.1
touch "$mk/checker_f.png"
run_make
check "touching checker_f.png: make succeeds" test $? -eq 0
check "touching checker_f.png re-bakes checker_f.tx" changed checker_f.tx
check "touching checker_f.png re-renders maps.tif" changed maps.tif
check "touching checker_f.png leaves key.z alone" same key.z
check "touching checker_f.png leaves key.shd alone" same key.shd
check "touching checker_f.png leaves sky.tx alone" same sky.tx
check "touching checker_f.png: make ran txmake on it" ran "txmake.*checker_f.png"
check "touching checker_f.png: make did not render shadow.rib" bash -c \
  "! grep -q 'render shadow.rib' '$tmp/make.out'"
(cd "$mk" && make -q BIN="$bin")
check "make -q: up to date after the texture rebuild" test $? -eq 0

# Touching the shadow pass: the light pass, the shadow map and the beauty pass.
snapshot
sleep 1.1
touch "$mk/shadow.rib"
run_make
check "touching shadow.rib: make succeeds" test $? -eq 0
check "touching shadow.rib re-renders key.z" changed key.z
check "touching shadow.rib re-bakes key.shd" changed key.shd
check "touching shadow.rib re-renders maps.tif" changed maps.tif
check "touching shadow.rib leaves checker_f.tx alone" same checker_f.tx
check "touching shadow.rib leaves sky.tx alone" same sky.tx
(cd "$mk" && make -q BIN="$bin")
check "make -q: up to date after the shadow rebuild" test $? -eq 0

# An archive both passes read: both passes (found through ribfilter's dependency lists only).
snapshot
sleep 1.1
touch "$mk/red_ball.rib"
run_make
check "touching red_ball.rib re-renders key.z" changed key.z
check "touching red_ball.rib re-renders maps.tif" changed maps.tif
check "touching red_ball.rib leaves checker_f.tx alone" same checker_f.tx

# make -q notices a change without doing anything.
snapshot
sleep 1.1
touch "$mk/sky.png"
(cd "$mk" && make -q BIN="$bin")
check "make -q exits 1 when sky.png changed" test $? -eq 1
check "make -q made nothing" same sky.tx

# The one-file scene: a shadowmap display gives the same map as zfile + txmake --shadow, and
# the same picture.
one=$tmp/one
mkdir "$one"
cp "$src/examples/maps"/*.rib "$src/examples/maps"/*.png "$one/"
(cd "$one" && "$bin/render" scene.rib) >"$tmp/one.out" 2>&1
check "render scene.rib succeeds" test $? -eq 0
check "render scene.rib is quiet" test ! -s "$tmp/one.out"
"$bin/imgview" diff "$one/key.shd" "$mk/key.shd" >"$tmp/diff" 2>&1
check "the shadowmap display's map equals txmake --shadow's" test $? -eq 0
"$bin/imgview" diff "$one/maps.tif" "$mk/maps.tif" >"$tmp/diff" 2>&1
check "scene.rib and the Makefile make the same picture" test $? -eq 0

# The one-file scene makes its shadow map itself: ribfilter --deps does not ask for it, even
# once it exists.
(cd "$one" && "$bin/ribfilter" --expand --deps scene.rib) >"$tmp/deps" 2>"$tmp/deps.err"
check "ribfilter --deps scene.rib succeeds" test $? -eq 0
check "ribfilter --deps scene.rib does not list key.shd (a Display of frame 1)" \
  bash -c "! grep -q 'key.shd' '$tmp/deps'"
check "ribfilter --deps scene.rib lists the pictures MakeTexture reads" grep -q '^checker_f.png$' \
  "$tmp/deps"
check "ribfilter --deps scene.rib is quiet" test ! -s "$tmp/deps.err"

summary
