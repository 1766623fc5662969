#!/bin/sh
# A demo's window under a virtual X server with a window manager: its title is set as UTF-8
# (_NET_WM_NAME, UTF8_STRING, with the typographic apostrophe and dash of the course's title) and
# it has a WM_CLASS; started --fullscreen it is full screen and exactly the screen's size.
# Exit 77 (CTest: skipped) when xvfb-run, openbox, xprop or xwininfo is missing.
# Usage: window_names.sh PROGRAM (03_hemicube_cells: "3. L’hémicube et ses cellules — ...")
for tool in xvfb-run openbox xprop xwininfo; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "SKIPPED: $tool is not installed; the window-name test did not run"
    exit 77
  fi
done
exec xvfb-run -a -s "-screen 0 1024x768x24" sh -c '
  openbox >/dev/null 2>&1 & wm=$!
  sleep 1
  "$1" --fullscreen >/dev/null 2>&1 & demo=$!
  id=""
  for k in $(seq 1 100); do # up to 20 s for the window (a loaded machine)
    id=$(xprop -root _NET_ACTIVE_WINDOW 2>/dev/null | sed -n "s/.*# \(0x[0-9a-f]*\).*/\1/p")
    [ -n "$id" ] && [ "$id" != "0x0" ] && xprop -id "$id" _NET_WM_NAME | grep -q UTF8_STRING && break
    sleep 0.2
  done
  sleep 1
  status=0
  names=$(xprop -id "$id" _NET_WM_NAME WM_CLASS _NET_WM_STATE)
  geometry=$(xwininfo -id "$id")
  echo "$names"
  echo "$names" | grep -q "_NET_WM_NAME(UTF8_STRING) = \"3. L’hémicube et ses cellules — " || { echo "FAIL: _NET_WM_NAME"; status=1; }
  echo "$names" | grep -q "WM_CLASS(STRING) = \"03_hemicube_cells\", \"Radiosity\"" || { echo "FAIL: WM_CLASS"; status=1; }
  echo "$names" | grep -q "_NET_WM_STATE_FULLSCREEN" || { echo "FAIL: not full screen"; status=1; }
  echo "$geometry" | grep -q "Width: 1024" && echo "$geometry" | grep -q "Height: 768" || { echo "FAIL: not 1024x768"; echo "$geometry"; status=1; }
  kill "$demo" "$wm" 2>/dev/null
  exit $status' _ "$1"
