#!/bin/sh
# With no display, a window program must say so in one line naming its offscreen twin, exit 2.
out=$(env -u DISPLAY "$1" 2>&1); status=$?
echo "$out"
[ "$status" -eq 2 ] || { echo "expected exit status 2, got $status"; exit 1; }
echo "$out" | grep -q -- "-offscreen --out" || { echo "message does not name the offscreen twin"; exit 1; }
[ "$(echo "$out" | wc -l)" -eq 1 ] || { echo "expected one line"; exit 1; }
