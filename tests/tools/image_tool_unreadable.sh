#!/bin/sh
# image_tool answers 3 for a missing or corrupt image in every check, and
# still 0 / 1 for readable ones (so the 3 is not everything's answer).
#   image_tool_unreadable.sh IMAGE_TOOL GOOD_PNG OUT_DIR
tool=$1 good=$2 out=$3
mkdir -p "$out"
corrupt="$out/corrupt.png"
printf 'not a png' > "$corrupt"
missing="$out/no-such-image.png"
rm -f "$missing"
fail=0
expect() { # expect STATUS ARGS...
  want=$1; shift
  "$tool" "$@" >/dev/null 2>&1
  got=$?
  if [ "$got" != "$want" ]; then echo "image_tool $*: exit $got, expected $want"; fail=1; fi
}
for bad in "$missing" "$corrupt"; do
  expect 3 identical "$good" "$bad"
  expect 3 identical "$bad" "$good"
  expect 3 differ "$good" "$bad"
  expect 3 differ "$bad" "$good" 0.01
  expect 3 compare "$good" "$bad" "$out/diff.png"
  expect 3 not-blank "$bad"
  expect 3 darker "$bad" "$good" 0.01
done
expect 0 identical "$good" "$good"
expect 1 differ "$good" "$good"
expect 1 differ "$good" "$good" 0.0001
expect 0 not-blank "$good"
expect 2 identical "$good"
exit $fail
