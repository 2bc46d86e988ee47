#!/usr/bin/env bash
# End-to-end checks of the imgview command line: diff (verdicts, exit codes, JSON, heat map,
# agreement with OpenImageIO's idiff), info and --montage.
#   tests/tools/imgview.sh BIN_DIR SOURCE_DIR
set -u
bin=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
imgview=$bin/imgview
source "$(dirname "${BASH_SOURCE[0]}")/check.bash"
skip() { echo "SKIP: $1"; }

"$imgview" --help >"$tmp/help" 2>&1
check "--help exits 0" test $? -eq 0
check "--help lists the subcommands" grep -q "diff" "$tmp/help"
"$imgview" diff --help >"$tmp/help" 2>&1
check "diff --help describes the heat map scale" grep -q "largest difference" "$tmp/help"
"$imgview" --no-such-option >/dev/null 2>&1
check "unknown option exits 2" test $? -eq 2
"$imgview" >/dev/null 2>&1
check "nothing to do exits 2" test $? -eq 2
"$imgview" diff "$tmp/one.exr" >/dev/null 2>&1
check "diff with one image exits 2" test $? -eq 2

if ! command -v oiiotool >/dev/null; then
  skip "oiiotool not installed (Debian openimageio-tools): image tests"
  echo "$pass passed, $fail failed"
  test "$fail" -eq 0
  exit
fi

# Test images, 16x16 RGB float unless said otherwise.
cd "$tmp" || exit 1
oiiotool --pattern constant:color=0.5,0.5,0.5 16x16 3 -o grey.exr
oiiotool --pattern fill:top=0,0,0:bottom=1,1,1 16x16 3 -o ramp.exr
oiiotool grey.exr --noise:type=gaussian:mean=0:stddev=0.05:seed=7 -o noisy.exr
oiiotool grey.exr --noise:type=uniform:min=-0.0005:max=0.0005:seed=3 -o close.exr
oiiotool --pattern constant:color=0.5,0.5,0.5 16x16 3 --box:color=0.6,0.5,0.5 2,2,3,3 -o spot.exr
oiiotool --pattern constant:color=0.5,0.5,0.5 16x8 3 -o short.exr
oiiotool --pattern constant:color=0.5,0.5,0.5 16x16 4 -o rgba.exr
oiiotool ramp.exr -d uint8 -o ramp.png
oiiotool noisy.exr -d uint8 -o noisy.png
cp grey.exr same.exr

# Exit status family: idiff 0 ok / 1 warn -> 0, 2 fail -> 1, 3 size / 4 file -> 2.
family() {
  case $1 in 0 | 1) echo 0 ;; 2) echo 1 ;; *) echo 2 ;; esac
}
agree() {  # agree NAME A B [imgview options] -- [idiff options]
  local name=$1 a=$2 b=$3
  shift 3
  local ours=() theirs=()
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do ours+=("$1"); shift; done
  [ $# -gt 0 ] && shift
  theirs=("$@")
  "$imgview" diff "$a" "$b" "${ours[@]}" --json >"$tmp/ours.json" 2>/dev/null
  local our_status=$?
  idiff -v "${theirs[@]}" "$a" "$b" >"$tmp/idiff.txt" 2>&1
  local idiff_status=$?
  check "$name: exit $our_status like idiff's $idiff_status" \
    test "$our_status" -eq "$(family "$idiff_status")"
  local their_rmse our_rmse
  their_rmse=$(sed -n 's/.*RMS error = \([^ ]*\).*/\1/p' "$tmp/idiff.txt")
  our_rmse=$(python3 -c 'import json,sys; print(json.load(sys.stdin).get("rmse"))' <"$tmp/ours.json" 2>/dev/null)
  if [ -n "$their_rmse" ]; then
    check "$name: RMSE $our_rmse vs idiff $their_rmse" \
      python3 -c "import sys; sys.exit(abs(float('$our_rmse') - float('$their_rmse')) > 1e-6)"
    echo "  $name: imgview rmse $our_rmse, idiff $their_rmse, exit $our_status / idiff $idiff_status"
  fi
}

agree "identical" grey.exr same.exr
agree "grey vs ramp" grey.exr ramp.exr
agree "grey vs gaussian noise" grey.exr noisy.exr
agree "noise within --fail 0.01" grey.exr close.exr --fail 0.01 -- -fail 0.01
# Over --warn, within --fail: image::diff says warn; idiff 2.4.7 says PASS (exit 0) here, and
# WARNING (exit 1) only when some pixel is over -fail but within -failpercent. Same exit family.
agree "noise over --warn, within --fail" grey.exr close.exr --warn 1e-5 --fail 0.01 -- -warn 1e-5 -fail 0.01
"$imgview" diff grey.exr close.exr --warn 1e-5 --fail 0.01 >"$tmp/out"
check "over --warn only: exit 0" test $? -eq 0
check "over --warn only: verdict warn" grep -q "^warn: " "$tmp/out"
agree "one spot allowed by --fail-percent" grey.exr spot.exr --fail-percent 5 -- -failpercent 5
agree "one spot over --fail-percent" grey.exr spot.exr --fail-percent 1 -- -failpercent 1
agree "spot over --hard-fail" grey.exr spot.exr --fail-percent 5 --hard-fail 0.05 -- -failpercent 5 -hardfail 0.05
agree "spot within --hard-fail" grey.exr spot.exr --fail-percent 5 --hard-fail 0.2 -- -failpercent 5 -hardfail 0.2
agree "warn percent" grey.exr spot.exr --warn 1e-6 --fail 1 --warn-percent 10 -- -warn 1e-6 -fail 1 -warnpercent 10
agree "8-bit PNGs" ramp.png noisy.png
# (idiff 2.4 compares images of different sizes over their union; imgview refuses, exit 2.)
agree "missing file" grey.exr missing.exr

"$imgview" diff grey.exr short.exr >"$tmp/out" 2>"$tmp/err"
check "different size exits 2" test $? -eq 2
check "different size says so" grep -q "differ in size: 16x16, 3 channels vs 16x8, 3 channels" "$tmp/err"
"$imgview" diff grey.exr rgba.exr >/dev/null 2>"$tmp/err"
check "different channel count exits 2" test $? -eq 2
check "different channel count says so" grep -q "3 channels vs 16x16, 4 channels" "$tmp/err"
"$imgview" diff grey.exr missing.exr >/dev/null 2>"$tmp/err"
check "missing file exits 2" test $? -eq 2
check "missing file is named" grep -q "missing.exr" "$tmp/err"
"$imgview" diff grey.exr "$src/README.md" >/dev/null 2>&1
check "a file that is no image exits 2" test $? -eq 2

"$imgview" diff grey.exr noisy.exr >"$tmp/out"
check "differing images exit 1" test $? -eq 1
check "text names the verdict" grep -q "^fail: 16x16, 3 channels" "$tmp/out"
check "text has RMSE and PSNR" grep -q "RMS error .*PSNR .* dB" "$tmp/out"
check "text has the max error location" grep -q "max error .* at ([0-9]*, [0-9]*) channel [RGB]" "$tmp/out"
check "text has per-channel RMSE" grep -q "RMS error per channel: R .* G .* B " "$tmp/out"
check "text has the threshold counts" grep -q "256 pixels (100%) over fail 1e-06" "$tmp/out"
check "text has SSIM" grep -q "^  SSIM 0\.[0-9]" "$tmp/out"
"$imgview" diff grey.exr same.exr >"$tmp/out"
check "identical images exit 0" test $? -eq 0
check "identical images match" grep -q "^match:" "$tmp/out"
check "identical images have SSIM 1" grep -q "^  SSIM 1$" "$tmp/out"

for pair in "grey.exr same.exr" "grey.exr noisy.exr" "grey.exr short.exr"; do
  # shellcheck disable=SC2086
  "$imgview" diff $pair --json >"$tmp/j" 2>/dev/null
  check "--json parses ($pair)" python3 -c 'import json,sys; json.load(sys.stdin)' <"$tmp/j"
done
"$imgview" diff grey.exr noisy.exr --json >"$tmp/j"
check "--json has ssim, psnr and counts" python3 -c '
import json, sys
j = json.load(sys.stdin)
assert j["verdict"] == "fail" and 0 < j["ssim"] < 1 and j["psnr"] > 20, j
assert j["fail_count"] == 256 and j["max_channel"] in "RGB" and set(j["channel_rmse"]) == {"R", "G", "B"}
' <"$tmp/j"

"$imgview" diff grey.exr spot.exr --out "$tmp/heat.png" >/dev/null
check "--out writes a PNG" test "$(head -c 4 "$tmp/heat.png" | od -An -c | tr -d ' ')" = "211PNG"
check "--out leaves no temporary file" test "$(ls "$tmp" | grep -c '\.tmp')" -eq 0
oiiotool --stats "$tmp/heat.png" >"$tmp/heat.txt" 2>&1
check "the heat map has the image size" grep -q "16 x  *16, 3 channel, uint8 png" "$tmp/heat.txt"
check "the heat map is white at the difference" grep -q "Stats Max: 255 255 255 " "$tmp/heat.txt"
check "the heat map is black elsewhere" grep -q "Stats Min: 0 0 0 " "$tmp/heat.txt"
"$imgview" diff grey.exr spot.exr --out "$tmp/nodir/heat.png" >/dev/null 2>&1
check "--out to a missing directory exits 2" test $? -eq 2

"$imgview" info grey.exr "$src/tests/data/images/mip_tiled.exr" >"$tmp/info"
check "info exits 0" test $? -eq 0
check "info prints the size" grep -q "grey.exr: 16x16, 3 channels (R, G, B), float, openexr" "$tmp/info"
check "info prints tiles and mip levels" grep -q "tiles 16x16, 6 mip levels" "$tmp/info"
check "info prints metadata" grep -q '  compression = "zip"' "$tmp/info"
"$imgview" info missing.exr >/dev/null 2>&1
check "info of a missing file exits 2" test $? -eq 2

"$imgview" --montage "$tmp/sheet.png" --montage-height 32 grey.exr ramp.png noisy.exr 2>"$tmp/err"
check "--montage exits 0" test $? -eq 0
oiiotool --info "$tmp/sheet.png" >"$tmp/sheet.txt" 2>&1
check "--montage writes three 32-pixel-high images side by side" grep -q "112 x  *[0-9]*, 3 channel" "$tmp/sheet.txt"
"$imgview" --montage "$tmp/sheet.png" grey.exr missing.exr >/dev/null 2>&1
check "--montage with a missing file exits 2" test $? -eq 2

summary
