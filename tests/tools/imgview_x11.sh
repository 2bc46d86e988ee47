#!/usr/bin/env bash
# imgview's X11 window, for real under Xvfb: open images, read the window's pixels back from the X
# server (x11probe: XGetImage, not imgview), send keys and mouse events (XSendEvent) and check
# what the window shows after them; then a render with a framebuffer display, whose window must
# hold exactly the pixels of the file render wrote. Skipped, saying so, without Xvfb.
#   tests/tools/imgview_x11.sh BIN_DIR SOURCE_DIR
set -u
bin=$(cd "$1" && pwd)
imgview=$bin/imgview
probe=$bin/x11probe
render=$bin/render
source "$(dirname "${BASH_SOURCE[0]}")/check.bash"

if ! command -v Xvfb >/dev/null; then
  echo "Xvfb not installed: the X11 window tests are skipped (scripts/setup installs xvfb)"
  exit 0
fi
if [ ! -x "$probe" ]; then
  echo "x11probe not built (no libx11-dev when configured): the X11 window tests are skipped"
  exit 0
fi

# A free display: Xvfb picks the number and writes it to fd 3.
Xvfb -displayfd 3 -screen 0 800x600x24 -nolisten tcp 3>"$tmp/display" 2>"$tmp/xvfb.log" &
xvfb=$!
trap 'kill $xvfb 2>/dev/null; wait $xvfb 2>/dev/null; rm -rf "$tmp"' EXIT
for _ in $(seq 100); do
  [ -s "$tmp/display" ] && break
  sleep 0.1
done
if [ ! -s "$tmp/display" ]; then
  echo "FAIL: Xvfb did not start"
  cat "$tmp/xvfb.log"
  exit 1
fi
export DISPLAY=":$(head -1 "$tmp/display")"

# Retries a check for up to 5 s (the window draws asynchronously).
eventually() {
  for _ in $(seq 50); do
    "$@" && return 0
    sleep 0.1
  done
  "$@"
}
pixel_is() { [ "$("$probe" pixel "$win" "$1" "$2")" = "$3" ]; }
same_image() { "$imgview" diff "$1" "$2" >/dev/null; }
# Waits up to 5 s for a viewer started here to quit, then kills it; returns its exit status.
stop() {
  for _ in $(seq 50); do
    kill -0 "$1" 2>/dev/null || break
    sleep 0.1
  done
  kill "$1" 2>/dev/null
  wait "$1"
}
title_has() { "$probe" title "$win" | grep -qF -- "$1"; }

# 96 × 64: red for x < 32, blue beyond; a green image; colour with a Z channel (2 left, 6 right).
oiiotool --pattern constant:color=1,0,0 32x64 3 --pattern constant:color=0,0,1 96x64 3 \
  --paste +0+0 -o "$tmp/rb.png" >/dev/null
oiiotool --pattern constant:color=0,1,0 96x64 3 -o "$tmp/g.png" >/dev/null
oiiotool --pattern constant:color=0.2,0.4,0.6,2 32x64 4 \
  --pattern constant:color=0.2,0.4,0.6,6 96x64 4 --paste +0+0 --chnames R,G,B,Z \
  -o "$tmp/z.exr" >/dev/null

"$imgview" "$tmp/rb.png" "$tmp/g.png" "$tmp/z.exr" >"$tmp/out" 2>"$tmp/err" &
viewer=$!
win=$("$probe" find "rb.png" 10)
check "a window titled after the file opens" test -n "$win"
check "the window is the image's size" test "$("$probe" size "$win")" = "96 64"
check "the title names size, zoom and channel" eventually title_has "96x64  1:1  RGB"
check "1:1: red at (20, 10)" eventually pixel_is 20 10 "255 0 0"
check "1:1: blue at (40, 10)" pixel_is 40 10 "0 0 255"
"$probe" shot "$win" "$tmp/shot.ppm"
check "the screenshot is the image, pixel for pixel" same_image "$tmp/shot.ppm" "$tmp/rb.png"

# + zooms 2:1 about the centre (48, 32): window x 20 shows image x 34 (blue), x 10 image x 29.
"$probe" key "$win" plus
check "+ zooms to 2:1 (title)" eventually title_has "2:1"
check "2:1: (20, 10) now blue" eventually pixel_is 20 10 "0 0 255"
check "2:1: (10, 10) still red" pixel_is 10 10 "255 0 0"
# The wheel (button 5) zooms out about the cursor, back to 1:1 at the centre.
"$probe" button "$win" 5 48 32
check "the wheel zooms back to 1:1" eventually pixel_is 20 10 "255 0 0"
# Dragging 10 pixels right moves the image: window x 40 shows image x 30 (red).
"$probe" drag "$win" 50 30 60 30
check "a drag pans the image" eventually pixel_is 40 10 "255 0 0"
check "the left 10 columns are background after the drag" pixel_is 5 10 "48 48 48"
"$probe" motion "$win" 15 5
check "the pixel under the cursor is read out" eventually title_has "x=5 y=5  R=1 G=0 B=0"
"$probe" key "$win" Right
"$probe" key "$win" Left
"$probe" key "$win" f
check "f fits the image again" eventually pixel_is 5 10 "255 0 0"

"$probe" key "$win" b
check "b shows blue as grey: red is black" eventually pixel_is 20 10 "0 0 0"
check "b: blue is white" pixel_is 40 10 "255 255 255"
"$probe" key "$win" c
"$probe" key "$win" E
check "E lowers the exposure half a stop: 1 → 0.707 → 180" eventually pixel_is 20 10 "180 0 0"
check "the title shows the exposure" title_has "exposure -0.5"
"$probe" key "$win" bracketright
check "] raises gamma to 1.1: 0.7071^(1/1.1) = 0.7297 → 186" eventually pixel_is 20 10 "186 0 0"
"$probe" key "$win" 0
check "0 resets exposure and gamma" eventually pixel_is 20 10 "255 0 0"

"$probe" key "$win" n
check "n shows the next image" eventually title_has "g.png [2/3]"
check "the green image is drawn" eventually pixel_is 20 10 "0 255 0"
"$probe" key "$win" space
check "space shows the third image" eventually title_has "z.exr [3/3]"
check "its colour: 0.2 0.4 0.6" eventually pixel_is 20 10 "51 102 153"
"$probe" key "$win" z
check "z shows depth as grey: the nearest (2) black" eventually pixel_is 20 10 "0 0 0"
check "z: the farthest (6) white" pixel_is 40 10 "255 255 255"
"$probe" key "$win" BackSpace
check "BackSpace goes back" eventually title_has "g.png [2/3]"
"$probe" key "$win" a
check "a on an image without alpha says so" eventually title_has "no alpha channel"

"$probe" key "$win" q
stop $viewer
check "q quits with status 0" test $? -eq 0
check "nothing on stderr" test ! -s "$tmp/err"

# The framebuffer display: render starts imgview --framebuffer and streams the buckets to it.
cat >"$tmp/fb.rib" <<'EOF'
Display "fb.tif" "framebuffer" "rgb"
Format 96 64 1
Projection "perspective" "fov" 40
PixelSamples 2 2
Option "limits" "bucketsize" [16 16]
Translate 0 0 5
WorldBegin
  Color [1 0.5 0]
  Surface "constant"
  Sphere 1 -1 1 360
WorldEnd
EOF
(cd "$tmp" && "$render" fb.rib) 2>"$tmp/render.err"
check "render with a framebuffer display exits 0" test $? -eq 0
check "render says nothing when the window works" test ! -s "$tmp/render.err"
check "the file is written too" test -s "$tmp/fb.tif"
win=$("$probe" find "fb.tif" 10)
check "render opened a window titled after the display" test -n "$win"
check "the window reports the finished frame" eventually title_has "(done)"
check "the window is the frame's size" test "$("$probe" size "$win")" = "96 64"
"$probe" shot "$win" "$tmp/fbshot.ppm"
check "the window shows the file's pixels exactly" same_image "$tmp/fbshot.ppm" "$tmp/fb.tif"
# Orange 1 0.5 0: 0.5 quantizes to 127 or 128 with the dither.
check "the sphere's centre is orange" grep -qE '^255 12[78] 0$' <("$probe" pixel "$win" 48 32)
check "the corner is black" pixel_is 1 1 "0 0 0"
"$probe" key "$win" q
gone() { ! "$probe" find "$1" 0 >/dev/null 2>&1; }
check "q closes render's window" eventually gone "fb.tif"

# A window left open does not hold render's output pipe: the pipeline ends with render.
(cd "$tmp" && set -o pipefail && timeout 30 "$render" fb.rib 2>&1 | timeout 30 cat >"$tmp/piped.out")
check "render | cat ends while the window is open" test $? -eq 0
win=$("$probe" find "fb.tif" 10)
check "the window is there" test -n "$win"
"$probe" key "$win" q
check "q closes it" eventually gone "fb.tif"

# The stream recorded (RIBKIT_IMGVIEW names the viewer render starts) and replayed from a file.
printf '#!/bin/sh\ncat >"%s/rec.fb"\n' "$tmp" >"$tmp/rec.sh"
chmod +x "$tmp/rec.sh"
(cd "$tmp" && RIBKIT_IMGVIEW="$tmp/rec.sh" "$render" fb.rib) 2>/dev/null
for _ in $(seq 50); do [ -s "$tmp/rec.fb" ] && break; sleep 0.1; done
check "the recorded stream starts RIBKITFB, version 1" \
  test "$(head -c 12 "$tmp/rec.fb" | od -An -tx1 | tr -d ' \n')" = 5249424b4954464201000000
# 96×64 in 16×16 buckets: 24 buckets, each 8 + 16 + 16·16·3·4 bytes; the final frame
# 8 + 16 + 96·64·3·4; header 8 + 20 + 3·5 + 4 + 6; end 12; start 12.
want=$((12 + 53 + 24 * (24 + 3072) + 24 + 73728 + 12))
check "the stream has 24 buckets, the final frame and the end ($want bytes)" \
  test "$(wc -c <"$tmp/rec.fb")" -eq $want
"$imgview" --framebuffer "$tmp/rec.fb" 2>"$tmp/replay.err" &
viewer=$!
win=$("$probe" find "fb.tif" 10)
check "the replayed stream ends done" eventually title_has "(done)"
"$probe" shot "$win" "$tmp/replay.ppm"
check "the replayed window equals the file" same_image "$tmp/replay.ppm" "$tmp/fb.tif"
"$probe" key "$win" q
stop $viewer
# Bucket by bucket: through a FIFO, the header and the first bucket only, then the rest.
mkfifo "$tmp/live.fb"
"$imgview" --framebuffer "$tmp/live.fb" 2>"$tmp/live.err" &
viewer=$!
exec 3>"$tmp/live.fb"
head -c $((12 + 53 + 24 + 3072)) "$tmp/rec.fb" >&3
win=$("$probe" find "fb.tif" 10)
check "one bucket of 24: the title says rendering 4%" eventually title_has "(rendering 4%)"
"$probe" shot "$win" "$tmp/part.ppm"
check "after one bucket the window is not yet the image" test "$(
  "$imgview" diff "$tmp/part.ppm" "$tmp/fb.tif" >/dev/null 2>&1
  echo $?
)" -eq 1
tail -c +$((12 + 53 + 24 + 3072 + 1)) "$tmp/rec.fb" >&3
exec 3>&-
check "the rest of the stream completes the window" eventually title_has "(done)"
"$probe" shot "$win" "$tmp/full.ppm"
check "and it equals the file" same_image "$tmp/full.ppm" "$tmp/fb.tif"
"$probe" key "$win" q
stop $viewer

# Without its end message the stream is a stopped render: shown, and said.
head -c $((want - 12)) "$tmp/rec.fb" >"$tmp/cut.fb"
"$imgview" --framebuffer "$tmp/cut.fb" 2>"$tmp/cut.err" &
viewer=$!
win=$("$probe" find "fb.tif" 10)
check "a stream cut before its end says render stopped" eventually title_has "(render stopped)"
check "and warns on stderr" grep -q "ended before its end message" "$tmp/cut.err"
"$probe" key "$win" q
stop $viewer

# A broken stream is an error, not a crash.
printf 'GIF89a-not-a-stream' >"$tmp/bad.fb"
"$imgview" --framebuffer "$tmp/bad.fb" 2>"$tmp/bad.err"
check "a stream that is not one exits 2" test $? -eq 2
check "and says why" grep -q "not a ribkit framebuffer stream" "$tmp/bad.err"

# Without a display render writes the file and says so once.
rm -f "$tmp/fb.tif"
(cd "$tmp" && env -u DISPLAY "$render" fb.rib) 2>"$tmp/render.err"
check "without \$DISPLAY render still exits 0" test $? -eq 0
check "the file is written" test -s "$tmp/fb.tif"
check "render says the image goes to the file" grep -q "no window (\$DISPLAY is not set)" "$tmp/render.err"
check "said once" test "$(wc -l <"$tmp/render.err")" -eq 1

summary
