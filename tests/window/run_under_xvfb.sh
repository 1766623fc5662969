#!/bin/sh
# Runs a window program under a virtual X server; exit 77 (CTest: skipped) when xvfb-run is absent.
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "SKIPPED: xvfb-run is not installed (apt-get install xvfb); the window test did not run"
  exit 77
fi
exec xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
