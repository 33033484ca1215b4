#!/usr/bin/env bash
# The main job: generate every primitive, validate, export and render into the folder given (out/).
# Three streams run side by side on the machine's cores, each stopping at its first failure:
# the primitives and their reports, the solar system's animation, and its exports and picture.
# The demo fails if any of them fails.
set -euo pipefail
OUT=${1:-out}
MESHGEN=${MESHGEN:-.venv/bin/meshgen}
mkdir -p "$OUT/meshes" "$OUT/gltf"
LOGS=$(mktemp -d)
# each stream is a process group of its own (job control), so that a failure, Ctrl-C or
# SIGTERM stops every stream still running, its meshgen calls included
set -m
STREAMS=()
stop_streams() {
  local pid
  for pid in "${STREAMS[@]}"; do kill -TERM -- "-$pid" 2>/dev/null || true; done
}
trap 'stop_streams; rm -rf "$LOGS"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

primitives() {
  echo "== generating every primitive and the teapot into $OUT/meshes"
  "$MESHGEN" plane 2 4 "$OUT/meshes/plane.3d"
  "$MESHGEN" box 1 2 3 4 "$OUT/meshes/box.3d"
  "$MESHGEN" sphere 1 32 16 "$OUT/meshes/sphere.3d"
  "$MESHGEN" cone 1 2 32 8 "$OUT/meshes/cone.3d"
  "$MESHGEN" cylinder 1 2 32 4 "$OUT/meshes/cylinder.3d"
  "$MESHGEN" torus 1 0.3 48 24 "$OUT/meshes/torus.3d"
  "$MESHGEN" patch 10 "$OUT/meshes/teapot.3d"

  echo "== meshgen info"
  "$MESHGEN" info "$OUT"/meshes/*.3d

  echo "== validating (report for people: $OUT/validation.html; for machines: $OUT/validation.json)"
  local closed=("$OUT"/meshes/{box,sphere,cone,cylinder,torus}.3d)
  "$MESHGEN" validate "${closed[@]}" --format html -o "$OUT/validation.html"
  "$MESHGEN" validate "${closed[@]}" --format json -o "$OUT/validation.json"
  "$MESHGEN" validate "$OUT/meshes/plane.3d" --expect open --format md -o "$OUT/validation-plane.md"
  # the course's teapot is an open surface whose handle meets the body at single points: the
  # report shows it (exit 1 is its verdict, not a failure of the demo)
  "$MESHGEN" validate "$OUT/meshes/teapot.3d" --expect open --format html \
    -o "$OUT/validation-teapot.html" || echo "   see $OUT/validation-teapot.html"
}

animation() {
  echo "== rendering the solar system's animation"
  # the view of the picture below; the animation is Earth's 16 s year at twice its speed (8 s)
  "$MESHGEN" render "$OUT/solar_system/solar_system.xml" "$OUT/solar_system.gif" --size 480x270 \
    --frames 48 --duration 16 --speed 2 "${VIEW[@]}"
}

exports() {
  echo "== exporting the solar system"
  # a .gltf keeps its .bin and textures beside it: give it a folder of its own
  "$MESHGEN" convert "$OUT/solar_system/solar_system.xml" "$OUT/gltf/solar_system.gltf"
  for ext in glb usda usdc usdz; do
    "$MESHGEN" convert "$OUT/solar_system/solar_system.xml" "$OUT/solar_system.$ext"
  done
  echo "== rendering the solar system"
  "$MESHGEN" render "$OUT/solar_system/solar_system.xml" "$OUT/solar_system.png" --time 3 \
    --size 960x540 "${VIEW[@]}"
}

# a stream in the background: its output is kept and shown when it has ended
start() {
  ( set -e; "$1" ) > "$LOGS/$1.log" 2>&1 &
  eval "PID_$1=$!"
  STREAMS+=("$!")
}
finish() {
  local pid_var="PID_$1" status=0
  wait "${!pid_var}" || status=$?
  cat "$LOGS/$1.log"
  [ "$status" = 0 ] || { echo "demo: the $1 step failed (exit $status)" >&2; exit "$status"; }
}

start primitives

echo "== building the solar system demo into $OUT/solar_system"
SOLAR=$("$MESHGEN" scene demos --path solar_system)
"$MESHGEN" build "$SOLAR" -o "$OUT/solar_system" --generate-missing
"$MESHGEN" scene info "$OUT/solar_system/solar_system.xml" > "$OUT/solar_system/scene-info.txt"
head -n 7 "$OUT/solar_system/scene-info.txt"

# closer than the scene's camera (which keeps all eight planets in view all loop long),
# with the orbits, over the demos' starfield
VIEW=(--camera 8,30,48:0,-4,-4:50 --orbits --sky "$(dirname "$SOLAR")/textures/starfield.png")
start animation
start exports
finish primitives
finish exports
finish animation

echo "== done: $OUT"
ls -l "$OUT"
