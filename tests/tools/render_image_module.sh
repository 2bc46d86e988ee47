#!/usr/bin/env bash
# render loads OpenImageIO at run time (libcommon/image/module.h): no DT_NEEDED on it, the module
# build/lib/ribkit_image.so found from the binary's own location, and a clear error without it.
#   tests/tools/render_image_module.sh BIN_DIR SOURCE_DIR
set -u
bin=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
render=$bin/render
imgview=$bin/imgview
seed=$src/../shared/scenes/seed
source "$(dirname "${BASH_SOURCE[0]}")/check.bash"
cd "$tmp"

readelf -d "$render" >dynamic
check "readelf reads render" grep -q NEEDED dynamic
check "render has no DT_NEEDED on OpenImageIO" test "$(grep -c OpenImageIO dynamic)" -eq 0
check "the module is built beside bin/" test -f "$bin/../lib/ribkit_image.so"
nm -D --defined-only "$bin/../lib/ribkit_image.so" | awk '{print $3}' >exported
check "the module exports ribkit_image_backend and ribkit_image_shutdown alone" \
  test "$(sort exported | tr '\n' ' ')" = "ribkit_image_backend ribkit_image_shutdown "

# Built with jemalloc (RIBKIT_JEMALLOC, the default but under the sanitizers), render's
# allocations and those of the libraries it loads are jemalloc's: its statistics at exit say so.
if grep -q "libjemalloc" dynamic; then
  MALLOC_CONF=stats_print:true "$render" -o stats.tif --resolution 64x48 \
    "$seed/28_minimal_sphere.rib" 2>stats
  check "render runs with jemalloc's statistics on" test $? -eq 0
  check "jemalloc served its allocations" \
    grep -qE "^Allocated: [1-9][0-9]*, active" stats
fi

# Through the module: a file display, a texture made by MakeTexture and looked up.
"$render" -o sphere.tif --resolution 64x48 "$seed/28_minimal_sphere.rib" 2>err
check "the minimal sphere renders through the module" test $? -eq 0
check "and its display is a 64x48 TIFF" grep -q "64x48" <("$imgview" info sphere.tif)
"$render" -o sphere.exr --resolution 64x48 "$seed/28_minimal_sphere.rib" 2>err
check "an OpenEXR display too" test $? -eq 0
"$imgview" diff sphere.tif sphere.exr >/dev/null 2>&1
check "the same picture (8-bit against float, within idiff's tolerance)" test $? -ne 2

# MakeTexture from that picture (black outside the sphere), then a square painted with it under
# an ambient light: it differs from the same square without the map (then paintedplastic's
# texture is white).
cat >square.rib <<'RIB'
MakeTexture "sphere.tif" "sphere.tx" "clamp" "clamp" "box" 1 1
Format 32 24 1
Projection "orthographic"
WorldBegin
LightSource "ambientlight" 1 "intensity" 1
Translate 0 0 5
Surface "paintedplastic" "string texturename" "sphere.tx"
Polygon "P" [-2 -2 0  2 -2 0  2 2 0  -2 2 0] "st" [0 0 1 0 1 1 0 1]
WorldEnd
RIB
sed 's/"string texturename" "sphere.tx"//' square.rib >plain.rib
"$render" -o textured.tif square.rib 2>err
check "MakeTexture and a lookup through the module exit 0" test $? -eq 0
check "the texture file is made" test -s sphere.tx
"$render" -o plain.tif plain.rib 2>err
"$imgview" diff textured.tif plain.tif >/dev/null 2>&1
check "the map darkens the square" test $? -eq 1

# A renamed copy of the binary without the module: the scene still parses and renders, and every
# display write says which file is missing; --help needs no module.
mkdir -p alone/bin
cp "$render" alone/bin/render
alone/bin/render --help >help 2>&1
check "--help works without the module" test $? -eq 0
alone/bin/render -o none.tif --resolution 32x24 "$seed/28_minimal_sphere.rib" 2>err
check "without the module render exits 1" test $? -eq 1
check "the error names the module it looked for" grep -q "cannot load .*alone/lib/ribkit_image.so" err
check "it is the display's error" grep -q "error: Display: 'none.tif': image: cannot load" err
check "nothing is written" test ! -e none.tif

# A syntax error still reports and exits 1 (the background load is joined, not interrupted).
printf 'WorldBegin\nSphere 1 -1 1\nWorldEnd\n' >bad.rib
"$render" -o bad.tif bad.rib 2>err
check "a malformed Sphere exits 1" test $? -eq 1
check "and is reported with its file" grep -q "bad.rib:[0-9]*:1: error: Sphere: expected 4 numbers" err

summary
