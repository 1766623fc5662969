#!/bin/sh
# The hand-over of n / p (shell/window/run_window.cpp) under a virtual X server, with openbox
# when it is installed:
#  1. a step's program started with RAD_HANDOVER writes its byte once its first frame is drawn;
#  2. `n` starts the next step's program with the language, the size and RAD_HANDOVER, and the
#     program that pressed it keeps its window until that byte comes, then ends at once (the next
#     program here is a stand-in script that waits 2 s before it writes the byte);
#  3. when the next program ends without the byte, the program that pressed `n` stays.
# Usage: handover.sh DIR_OF_THE_DEMOS. Exit 77 (CTest: skipped) when xvfb-run is missing.
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "SKIPPED: xvfb-run is not installed; the hand-over test did not run"
  exit 77
fi
exec xvfb-run -a -s "-screen 0 1024x768x24" sh -c '
  demos=$1
  if command -v openbox >/dev/null 2>&1; then openbox >/dev/null 2>&1 & wm=$!; sleep 1; fi
  work=$(mktemp -d)
  trap "rm -rf \"$work\"; [ -n \"$wm\" ] && kill $wm 2>/dev/null" EXIT
  now() { date +%s.%N; }
  status=0
  fail() { echo "FAIL: $*"; status=1; }

  # 1. The real step 2 signals after its first frame
  RAD_HANDOVER="3 -1 -1" "$demos/02_hemisphere" --quit-after-frames 3 3>"$work/byte" >/dev/null 2>&1
  [ "$(cat "$work/byte")" = R ] || fail "02_hemisphere wrote no byte to RAD_HANDOVER"

  # 2. Step 1 hands over to a stand-in step 2 that signals after 2 s
  cp "$demos/01_form_factor" "$work/"
  cat >"$work/02_hemisphere" <<EOF
#!/bin/sh
echo "args \$*" >>"$work/log"
echo "variable \$RAD_HANDOVER" >>"$work/log"
echo "start \$(date +%s.%N)" >>"$work/log"
sleep 2
echo "signal \$(date +%s.%N)" >>"$work/log"
printf R >&\${RAD_HANDOVER%% *}
sleep 3
EOF
  chmod +x "$work/02_hemisphere"
  "$work/01_form_factor" --lang en --size 640x480 --keys n >/dev/null 2>&1 & parent=$!
  wait $parent
  ended=$(now)
  cat "$work/log"
  grep -q "^args --lang en --size 640x480" "$work/log" || fail "the language or the size not passed on"
  grep -q "^variable [0-9][0-9]* -\{0,1\}[0-9][0-9]* -\{0,1\}[0-9][0-9]*$" "$work/log" || fail "RAD_HANDOVER not set as FD X Y"
  signal=$(sed -n "s/^signal //p" "$work/log")
  [ -n "$signal" ] || fail "the stand-in never signalled"
  echo "parent ended $ended"
  # The program that pressed n ends after the byte, and soon after it (it polls every 10 ms)
  awk -v s="$signal" -v e="$ended" "BEGIN { exit !(e >= s && e - s < 1.5) }" ||
    fail "the program that pressed n ended at $ended, the signal came at $signal"

  # 3. A next program that ends without a frame: the window stays
  printf "#!/bin/sh\nexit 1\n" >"$work/02_hemisphere"
  "$work/01_form_factor" --keys n >/dev/null 2>&1 & parent=$!
  sleep 3
  if kill -0 $parent 2>/dev/null; then kill $parent; else fail "the program ended with no step on screen"; fi
  exit $status' _ "$1"
