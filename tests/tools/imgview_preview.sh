#!/usr/bin/env bash
# imgview FILE: the terminal preview, checked for real inside tmux (capture-pane -e keeps the
# colours): a red-over-blue image shows red cells above blue cells at the terminal's width.
#   tests/tools/imgview_preview.sh BIN_DIR SOURCE_DIR
set -u
unset DISPLAY  # the terminal preview, not the window
bin=$(cd "$1" && pwd)
imgview=$bin/imgview
source "$(dirname "${BASH_SOURCE[0]}")/check.bash"

oiiotool --pattern constant:color=1,0,0 16x8 3 -o "$tmp/r.png" \
  --pattern constant:color=0,0,1 16x8 3 -o "$tmp/b.png" >/dev/null
oiiotool "$tmp/r.png" "$tmp/b.png" --mosaic 1x2 -o "$tmp/rb.png" >/dev/null

"$imgview" --columns 8 "$tmp/rb.png" >"$tmp/out"
check "the preview exits 0" test $? -eq 0
check "the first line names the file and size" grep -q "rb.png: 16x16, 3 channels" "$tmp/out"
check "8 columns: 8 half-blocks per line" test "$(sed -n 2p "$tmp/out" | grep -o $'\xe2\x96\x80' | wc -l)" -eq 8
check "16 pixels high at 8 wide: 4 cell rows" test "$(wc -l <"$tmp/out")" -eq 5
check "red on top" grep -q '38;2;255;0;0m' <(sed -n 2p "$tmp/out")
check "blue below" grep -q '38;2;0;0;255m' <(sed -n 5p "$tmp/out")
"$imgview" "$tmp/missing.png" >/dev/null 2>"$tmp/err"
check "a missing file exits 2" test $? -eq 2

if command -v tmux >/dev/null; then
  sock="ribkit-preview-$$"
  tmux -L "$sock" new-session -d -x 60 -y 20 "'$imgview' '$tmp/rb.png'; sleep 20"
  for _ in $(seq 60); do
    sleep 0.3
    tmux -L "$sock" capture-pane -p -e -t 0 >"$tmp/pane" 2>/dev/null
    grep -q '0;0;255' "$tmp/pane" && break
  done
  tmux -L "$sock" kill-server 2>/dev/null
  check "tmux: the pane shows the file line" grep -q "rb.png: 16x16" "$tmp/pane"
  check "tmux: red cells at the top of the picture" grep -q '38;2;255;0;0' <(sed -n 2p "$tmp/pane")
  check "tmux: blue cells lower down" grep -q '0;0;255' "$tmp/pane"
  # 60 columns, 20 rows (17 for the picture = 34 pixels): the 16×16 image is not enlarged.
  check "tmux: scaled to fit, not enlarged (8 cell rows)" test "$(grep -c $'\xe2\x96\x80' "$tmp/pane")" -eq 8
else
  echo "tmux not installed: the tmux checks are skipped (scripts/setup installs it)"
fi

summary
