#!/bin/sh
# The README's pictures: a slice, a probe and the energy chart of the
# Cornell box's field at the default preset, written to FOLDER (nothing
# else is written; the field goes to a temporary folder). From the
# repository's root, to refresh the committed ones:
#   pipelines/readme_images.sh docs/images
# VLF names the vlf to run (default: ./vlf beside this folder).
set -eu
if [ $# -ne 1 ]; then
  echo "usage: $0 FOLDER" >&2
  exit 2
fi
root=$(cd "$(dirname "$0")/.." && pwd)
vlf=${VLF:-$root/vlf}
scene=$root/data/scenes/cornell-box.obj
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$1"
"$vlf" build "$scene" -o "$work/cornell.vdb" > "$work/build.log"
"$vlf" inspect "$work/cornell.vdb" --scene "$scene" --direction-near 0,1,0 -o "$1/slice.png"
"$vlf" inspect "$work/cornell.vdb" --scene "$scene" --probe 278,273,279 -o "$1/probe.png"
"$vlf" inspect "$work/cornell.vdb" --scene "$scene" --energy -o "$1/energy.png"
