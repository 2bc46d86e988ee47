#!/usr/bin/env bash
# Whole-program render timings: wall and CPU time (user + sys), peak RSS, the live grids' peak
# (--stats peak_grid_bytes) next to all grids' memory (total_grid_bytes: what a renderer keeping
# every grid until hiding holds) and micropolygons per wall second, for
#   - the quadric teapot benchmark (shared/scenes/bench/teapot_quadrics_big.rib), 2 threads;
#   - the book's patch teapot (shared/scenes/seed/04_teapot_patches.rib) at 640x480, 1 and 2
#     threads;
#   - 20 000 small spheres (generated here, deterministically, under BUILD_DIR/bench-data);
#   - one screen-filling sphere at ShadingRate 0.05 (640x480), for the memory bound.
# Each case runs RUNS times (default 1); the run with the median wall time is reported.
#   bench/render_timings.sh BUILD_DIR [THREADS_FOR_GENERATED_SCENES]
set -eu
build=$(cd "${1:-build}" && pwd)
threads=${2:-2}
runs=${RUNS:-1}
src=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
shared=$src/../shared/scenes
out=$build/bench-data
mkdir -p "$out"
render=$build/bin/render

# 20 000 spheres of radius 0.04 to 0.1 in a 8 × 6 × 8 box in front of the camera; positions
# from a Park–Miller generator (exact in awk's doubles, so every awk gives the same file).
spheres=$out/spheres_20000.rib
if [ ! -f "$spheres" ]; then
  awk 'BEGIN {
    x = 12345
    print "Format 640 480 1"
    print "PixelSamples 4 4"
    print "ShadingRate 1"
    print "Display \"spheres.tif\" \"file\" \"rgb\""
    print "Projection \"perspective\" \"fov\" 45"
    print "WorldBegin"
    print "LightSource \"distantlight\" 1 \"from\" [0 1 -1] \"to\" [0 0 0]"
    print "LightSource \"ambientlight\" 2 \"intensity\" 0.2"
    print "Surface \"plastic\""
    for (i = 0; i < 20000; ++i) {
      x = (x * 16807) % 2147483647; px = x / 2147483647 * 8 - 4
      x = (x * 16807) % 2147483647; py = x / 2147483647 * 6 - 3
      x = (x * 16807) % 2147483647; pz = x / 2147483647 * 8 + 6
      x = (x * 16807) % 2147483647; r = 0.04 + x / 2147483647 * 0.06
      x = (x * 16807) % 2147483647; c = x / 2147483647
      printf "AttributeBegin Color [%.3f %.3f 0.8] Translate %.4f %.4f %.4f Sphere %.4f %.4f %.4f 360 AttributeEnd\n", c, 1 - c, px, py, pz, r, -r, r
    }
    print "WorldEnd"
  }' >"$spheres.tmp"
  mv "$spheres.tmp" "$spheres"
fi

# A sphere of radius 1 whose near side is 0.6 from the eye: it covers the whole 40° frame.
fine=$out/sphere_rate005.rib
cat >"$fine" <<'RIB'
Format 640 480 1
PixelSamples 4 4
ShadingRate 0.05
Display "fine.tif" "file" "rgb"
Projection "perspective" "fov" 40
Translate 0 0 1.6
WorldBegin
LightSource "distantlight" 1 "from" [1 1 -1] "to" [0 0 0]
Surface "plastic"
Sphere 1 -1 1 360
WorldEnd
RIB

# run NAME THREADS RIB [render options...]: prints one table row.
run() {
  local name=$1 t=$2 rib=$3
  shift 3
  local rows=()
  for ((k = 0; k < runs; ++k)); do
    /usr/bin/time -f "%e %U %S %M" -o "$out/time.txt" \
      "$render" --threads "$t" --stats "$out/stats.json" -o "$out/bench_out.tif" "$@" "$rib" \
      >/dev/null 2>"$out/err.txt" || { echo "$name: render failed:"; cat "$out/err.txt"; exit 1; }
    read -r wall user sys rss <"$out/time.txt"
    local mp grid
    mp=$(grep -o '"micropolygons": [0-9]*' "$out/stats.json" | awk '{s += $2} END {print s}')
    grid=$(grep -o '"peak_grid_bytes": [0-9]*' "$out/stats.json" | awk '{print $2}' | sort -n | tail -1)
    all=$(grep -o '"total_grid_bytes": [0-9]*' "$out/stats.json" | awk '{print $2}' | sort -n | tail -1)
    rows+=("$wall $user $sys $rss $mp $grid $all")
  done
  printf '%s\n' "${rows[@]}" | sort -n | sed -n "$(((runs + 1) / 2))p" |
    awk -v name="$name" -v t="$t" '{
      printf "| %s | %d | %.2f | %.2f | %.0f | %.1f | %.1f | %.2f | %.2f | %.2f |\n",
        name, t, $1, $2 + $3, $4 / 1024, $6 / 1048576, $7 / 1048576, $5 / 1e6, $5 / 1e6 / $1,
        $5 / 1e6 / ($2 + $3)
    }'
}

echo "| scene | threads | wall s | CPU s (user+sys) | peak RSS MB | live grids peak MB | all grids MB | Mmp | Mmp/s (wall) | Mmp/CPU s |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
run "teapot_quadrics_big 1800x1200 6x6 rate 0.25" 2 "$shared/bench/teapot_quadrics_big.rib"
run "04_teapot_patches 640x480" 1 "$shared/seed/04_teapot_patches.rib" --resolution 640x480
run "04_teapot_patches 640x480" 2 "$shared/seed/04_teapot_patches.rib" --resolution 640x480
run "20000 spheres 640x480 4x4" "$threads" "$spheres"
run "screen-filling sphere 640x480 rate 0.05" "$threads" "$fine"
