#!/usr/bin/env bash
# The main job: generate every primitive, validate, export and render into the folder given (out/).
set -euo pipefail
OUT=${1:-out}
MESHGEN=${MESHGEN:-.venv/bin/meshgen}
mkdir -p "$OUT/meshes"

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
CLOSED=("$OUT"/meshes/{box,sphere,cone,cylinder,torus}.3d)
# the HTML report renders a picture per mesh: it runs beside the others (two cores)
"$MESHGEN" validate "${CLOSED[@]}" --format html -o "$OUT/validation.html" &
HTML=$!
"$MESHGEN" validate "${CLOSED[@]}" --format json -o "$OUT/validation.json"
"$MESHGEN" validate "$OUT/meshes/plane.3d" --expect open --format md -o "$OUT/validation-plane.md"
# the course's teapot is an open surface whose handle meets the body at single points: the
# report shows it (exit 1 is its verdict, not a failure of the demo)
"$MESHGEN" validate "$OUT/meshes/teapot.3d" --expect open --format html \
  -o "$OUT/validation-teapot.html" || echo "   see $OUT/validation-teapot.html"
wait "$HTML"

echo "== building the solar system demo into $OUT/solar_system"
SOLAR=$("$MESHGEN" scene demos --path solar_system)
"$MESHGEN" build "$SOLAR" -o "$OUT/solar_system" --generate-missing
"$MESHGEN" scene info "$OUT/solar_system/solar_system.xml" > "$OUT/solar_system/scene-info.txt"
head -n 7 "$OUT/solar_system/scene-info.txt"

echo "== exporting the solar system"
mkdir -p "$OUT/gltf"
# a .gltf keeps its .bin and textures beside it: give it a folder of its own
"$MESHGEN" convert "$OUT/solar_system/solar_system.xml" "$OUT/gltf/solar_system.gltf"
for ext in glb usda usdc usdz; do
  "$MESHGEN" convert "$OUT/solar_system/solar_system.xml" "$OUT/solar_system.$ext"
done

echo "== rendering the solar system"
# the picture and the animation are made side by side (two cores); each must succeed
# closer than the scene's camera (which keeps all eight planets in view all loop long),
# with the orbits, over the demos' starfield; the animation is Earth's 16 s year at
# twice its speed (8 s)
"$MESHGEN" render "$OUT/solar_system/solar_system.xml" "$OUT/solar_system.png" --time 3 \
  --size 960x540 --camera 8,30,48:0,-4,-4:50 --orbits \
  --sky "$(dirname "$SOLAR")/textures/starfield.png" &
PICTURE=$!
"$MESHGEN" render "$OUT/solar_system/solar_system.xml" "$OUT/solar_system.gif" --size 480x270 \
  --frames 48 --duration 16 --speed 2 --camera 8,30,48:0,-4,-4:50 --orbits \
  --sky "$(dirname "$SOLAR")/textures/starfield.png"
wait "$PICTURE"

echo "== done: $OUT"
ls -l "$OUT"
