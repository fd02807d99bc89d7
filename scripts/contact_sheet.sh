#!/usr/bin/env bash
# The fur's contact sheet (docs/fur.md): the followed tribble close up under
# six pinned lights, one row per quality (low, high, reference), assembled
# into one image with ImageMagick's montage. The high row's frames are also
# the goldens tests/golden/sheet_*.png (tests/golden/CMakeLists.txt reads
# the light table below).
#   scripts/contact_sheet.sh [TRIBBLES] [OUT.jpg]   (defaults: build/tribbles, docs/fur_contact_sheet.jpg)
# Extra arguments for every frame (e.g. an old build's switches) go in SHEET_ARGS.
set -euo pipefail
cd "$(dirname "$0")/.."
tribbles=${1:-build/tribbles}
out=${2:-docs/fur_contact_sheet.jpg}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# name azimuth elevation (degrees; azimuth 0 shines from -z, into the follow
# camera's view: from behind the tribble)
lights() {
    cat <<'TABLE'
zenith 35 90
45_degrees 35 45
grazing 125 6
from_behind 0 15
wall_shade 35 10
dusk 300 3
TABLE
}

# The frame every cell and golden uses: the follow camera one second in.
FRAME="--seed 1 --camera follow --size 320x240 --fps 2 --frames 2"
frame_args() {
    # Culling only skips tribbles that cannot be seen: the same reference
    # image, a fraction of its time.
    cull=""
    [ "$1" = reference ] && cull="--set cull.enabled=1"
    echo --headless --no-music $FRAME --set light.pin=1 --set light.azimuth="$2" --set light.elevation="$3" \
        --quality "$1" $cull
}

cells=()
for quality in low high reference; do
    while read -r name azimuth elevation; do
        png="$work/${quality}_${name}.png"
        # shellcheck disable=SC2046,SC2086
        "$tribbles" $(frame_args "$quality" "$azimuth" "$elevation") ${SHEET_ARGS:-} --screenshot "$png" >/dev/null
        cells+=(-label "$quality, ${name//_/ }" "$png")
    done < <(lights)
done
montage "${cells[@]}" -tile 6x3 -geometry +2+2 -font DejaVu-Sans -pointsize 14 -background '#202020' -fill white "$out"
echo "$out"
