#!/usr/bin/env bash
# End-to-end checks of render on RIB scenes: files written, exit codes, the book's teapot with
# its bad Hyperboloid, overrides, statistics, stdin, thread-count determinism, missing shaders.
#   tests/tools/render.sh BIN_DIR SOURCE_DIR
set -u
bin=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
render=$bin/render
imgview=$bin/imgview
seed=$src/../shared/scenes/seed
source "$(dirname "${BASH_SOURCE[0]}")/check.bash"
cd "$tmp"

"$render" --help >help 2>&1
check "--help exits 0" test $? -eq 0
check "--help documents --crop" grep -q -- "--crop" help

# The smallest scene: 640×480 "ri.pic" TIFF, the defaultsurface headlight.
"$render" "$seed/28_minimal_sphere.rib" 2>err
check "the minimal sphere renders" test $? -eq 0
check "it writes ri.pic" test -s ri.pic
"$imgview" info ri.pic >info
check "ri.pic is a 640x480 TIFF" grep -q "640x480" info
check "no temporary file is left" test "$(ls | grep -c tmp)" -eq 0

# The book's quadric teapot: its Hyperboloid has 6 of 7 numbers. Reported with file and line,
# skipped, and the rest renders (as PRMan does); the _fixed twin has the spout.
"$render" -o bad.tif --resolution 160x120 "$seed/01_teapot_quadrics.rib" 2>err
check "the printed teapot exits 1" test $? -eq 1
check "the Hyperboloid is named with file and line" grep -q "01_teapot_quadrics.rib:38:1: error: Hyperboloid" err
check "the rest is still written" test -s bad.tif
"$render" -o fixed.tif --resolution 160x120 "$seed/01_teapot_quadrics_fixed.rib" 2>err
check "the fixed teapot exits 0" test $? -eq 0
"$imgview" diff bad.tif fixed.tif >/dev/null 2>&1
check "the spout makes the two differ" test $? -eq 1

# Overrides and statistics.
"$render" -o small.tif --resolution 64x48 --samples 1 --stats stats.json "$seed/82_spheres.rib" 2>err
check "--resolution --samples --stats exit 0" test $? -eq 0
check "--resolution sets the size" grep -q "64x48" <("$imgview" info small.tif)
check "--stats writes JSON with micropolygons" grep -q '"micropolygons": [1-9]' stats.json
check "--stats reports primitives culled before dicing" grep -q '"culled_before_dicing"' stats.json
cp "$seed/82_spheres.rib" mine.rib
"$render" --stats mine.rib 2>err </dev/null
check "--stats with a scene's name is a usage error (exit 2)" test $? -eq 2
check "--stats scene.rib leaves the scene alone" cmp -s mine.rib "$seed/82_spheres.rib"
check "--stats scene.rib says why" grep -q "looks like an input" err
"$render" -o small2.tif --resolution 16x12 --stats no/such/dir/s.json "$seed/82_spheres.rib" 2>err
check "an unwritable --stats file is a data error (exit 1)" test $? -eq 1
check "an unwritable --stats file is named" grep -q "no/such/dir/s.json: cannot write" err
"$render" -o crop.tif --resolution 64x48 --crop 0 0.5 0 0.5 "$seed/82_spheres.rib" 2>err
check "--crop writes the crop window's size" grep -q "32x24" <("$imgview" info crop.tif)

# Deterministic whatever the thread count.
"$render" -o t1.tif --threads 1 --resolution 96x64 "$seed/04_teapot_patches.rib" 2>/dev/null
"$render" -o t2.tif --threads 2 --resolution 96x64 "$seed/04_teapot_patches.rib" 2>/dev/null
"$imgview" diff --fail 0 t1.tif t2.tif >/dev/null 2>&1
check "1 and 2 threads give identical pixels" test $? -eq 0

# stdin, through ribfilter, as pipelines use it.
"$bin/ribfilter" --expand "$seed/33_readarchive.rib" 2>/dev/null | "$render" -o piped.tif --resolution 64x48 - 2>err
check "ribfilter --expand | render - works" test -s piped.tif

# A missing shader is an error naming the request; the object is shaded with defaultsurface.
printf 'Format 32 32 1\nDisplay "miss.tif" "file" "rgb"\nWorldBegin\nSurface "nosuchshader"\nSphere 1 -1 1 360\nWorldEnd\n' >miss.rib
"$render" miss.rib 2>err
check "a missing shader exits 1" test $? -eq 1
check "it names file, line and request" grep -q 'miss.rib:4:1: error: Surface: shader "nosuchshader" not found' err
check "the image is still written" test -s miss.tif
"$imgview" info miss.tif >/dev/null 2>&1
check "and readable" test $? -eq 0

# Usage errors.
"$render" --resolution 12 "$seed/28_minimal_sphere.rib" >/dev/null 2>&1
check "a bad --resolution exits 2" test $? -eq 2

# The bucket pipeline: a scene with splits, transparency, a random() shader and a back wall
# gives identical pixels (imgview diff: no pixel differs by 1e-6) and the same counts for 1, 2
# and 5 threads.
cat >noisy.sl <<'SL'
surface noisy() { Oi = Os; Ci = Oi * Cs * (0.5 + 0.5 * random()); }
SL
cat >det.rib <<'RIB'
Option "searchpath" "shader" [".:@"]
Format 96 72 1
PixelSamples 3 3
ShadingRate 0.5
Option "limits" "bucketsize" [8 8]
Display "det.tif" "file" "rgba"
Projection "perspective" "fov" 40
Translate 0 0 6
WorldBegin
Surface "noisy"
AttributeBegin Color [1 0 0] Translate -0.6 0 0 Sphere 1 -1 1 360 AttributeEnd
AttributeBegin Color [0 0 1] Opacity [0.5 0.5 0.5] Translate 0.6 0 -1 Sphere 1 -1 1 360 AttributeEnd
AttributeBegin Color [0 1 0] Translate 0 0 2 Patch "bilinear" "P" [-4 -4 0 4 -4 0 -4 4 0 4 4 0] AttributeEnd
WorldEnd
RIB
for t in 1 2 5; do
  "$render" -o det$t.tif --threads $t --stats det$t.json det.rib 2>det$t.err
  check "the pipeline scene renders with $t threads" test $? -eq 0
  grep -o '"[a-z_]*": [0-9]*[,}]' det$t.json | grep -v seconds | grep -v bytes >det$t.counts
done
"$imgview" diff det1.tif det2.tif >/dev/null 2>&1
check "1 and 2 threads: identical pixels" test $? -eq 0
"$imgview" diff det1.tif det5.tif >det15.diff 2>&1
check "1 and 5 threads: identical pixels" test $? -eq 0
check "1 and 5 threads: max error 0" grep -q "max error 0$" det15.diff
check "1 and 2 threads: the same counts" cmp -s det1.counts det2.counts
check "1 and 5 threads: the same counts" cmp -s det1.counts det5.counts
check "the scene splits" grep -q '"splits": [1-9]' det1.json
check "--stats reports occlusion culling" grep -q '"occlusion_culled_primitives": [0-9]' det1.json
check "--stats reports grids culled by occlusion" grep -q '"occlusion_culled_grids": [0-9]' det1.json
check "--stats reports the live grids' peak memory" grep -q '"peak_grid_bytes": [1-9]' det1.json
"$imgview" diff det1.tif "$tmp/fixed.tif" >/dev/null 2>&1
check "and the comparison can fail (a different image differs)" test $? -ne 0

# --progress draws only on a terminal: with stderr redirected nothing is added to it.
"$render" --progress -o prog.tif det.rib 2>prog.err
check "--progress exits 0" test $? -eq 0
check "--progress prints nothing when stderr is not a terminal" test ! -s prog.err
if command -v tmux >/dev/null; then
  sock=ribkit-render-$$
  tmux -L "$sock" new-session -d -x 100 -y 6 "'$render' --progress --threads 2 -o tp.tif --resolution 480x360 det.rib; sleep 20"
  for _ in $(seq 1 150); do
    tmux -L "$sock" capture-pane -p -t 0 >pane 2>/dev/null
    grep -q "100%" pane && break
    sleep 0.2
  done
  tmux -L "$sock" kill-server 2>/dev/null
  check "tmux: the bar reaches 100% with every bucket done" grep -q "100%  2700/2700 buckets" pane
  check "tmux: the bar is drawn" grep -q '^\[########################################\]' pane
else
  echo "tmux not installed: the --progress terminal check is skipped"
fi

summary
