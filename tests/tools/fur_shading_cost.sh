#!/bin/sh
# What the fur's look costs (issue 19): the flight at `high`, 1280x720, with
# today's fur shading (A) and without its new terms (B: no sky term, hair
# hue, self-shadow or rim), runs taking turns A B A B ... so a shared
# machine's load falls on both alike; prints each run's median frame time
# (--stats frame_ms.median) and the ratio of the medians of B over A.
#   tests/tools/fur_shading_cost.sh [TRIBBLES] [ROUNDS] [FRAMES]
set -eu
tribbles=${1:-build/tribbles}
rounds=${2:-3}
frames=${3:-12}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
old="--set fur.sky=0 --set fur.hair_hue=0 --set fur.self_shadow=0 --set fur.rim=0"
median_ms() { grep -A1 '"frame_ms"' "$1" | sed -n 's/.*"median": *\([0-9.]*\).*/\1/p'; }
i=0
while [ "$i" -lt "$rounds" ]; do
    for run in A B; do
        extra=""
        [ "$run" = B ] && extra=$old
        # shellcheck disable=SC2086
        "$tribbles" --headless --no-music --size 1280x720 --camera flight --fps 2 --frames "$frames" $extra \
            --stats "$work/$run$i.json" >/dev/null
        echo "$run $(median_ms "$work/$run$i.json")"
    done
    i=$((i + 1))
done | tee "$work/runs.txt"
awk '{ v[$1] = v[$1] " " $2 } END {
    for (k in v) { n = split(v[k], a, " "); for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
                   m[k] = (n % 2) ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2 }
    printf "median of medians: new shading %.2f ms, old shading %.2f ms, new / old %.3f\n", m["A"], m["B"], m["A"] / m["B"] }' "$work/runs.txt"
