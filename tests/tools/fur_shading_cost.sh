#!/bin/sh
# What the fur's look costs (issue 19): the flight at `high`, 1280x720, with
# today's fur shading (A) and without its new terms (B: no sky term, hair
# hue, self-shadow or rim), runs taking turns A B A B ... so a shared
# machine's load falls on both alike. Prints each run's median frame time
# (--stats frame_ms.median) and CPU seconds (user + system, every llvmpipe
# thread: steadier than wall time on a loaded machine), then A over B for
# the medians of both.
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
        /usr/bin/time -f "%U %S" -o "$work/cpu" "$tribbles" --headless --no-music --size 1280x720 --camera flight \
            --fps 2 --frames "$frames" $extra --stats "$work/$run$i.json" >/dev/null
        echo "$run $(median_ms "$work/$run$i.json") $(awk '{ print $1 + $2 }' "$work/cpu")"
    done
    i=$((i + 1))
done | tee "$work/runs.txt"
awk 'function median(list,   n, a, i, j, t) {
         n = split(list, a, " ")
         for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++) if (a[j] + 0 < a[i] + 0) { t = a[i]; a[i] = a[j]; a[j] = t }
         return (n % 2) ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2 }
     { ms[$1] = ms[$1] " " $2; cpu[$1] = cpu[$1] " " $3 }
     END { a = median(ms["A"]); b = median(ms["B"]); ca = median(cpu["A"]); cb = median(cpu["B"])
           printf "frame ms (median of run medians): new %.1f, old %.1f, new / old %.3f\n", a, b, a / b
           printf "CPU s per run (median): new %.1f, old %.1f, new / old %.3f\n", ca, cb, ca / cb }' "$work/runs.txt"
