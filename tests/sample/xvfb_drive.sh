#!/usr/bin/env bash
# Drives the real penumbra-game window under Xvfb: holds W for a second and a half with xdotool
# (XTEST events into the focused window, as a person's key presses), then stops the game with
# SIGTERM and checks from its --state-out file that the character moved away from the start.
# Exits 77 (ctest: skipped) when xvfb-run or xdotool is missing, 1 in CI (CI set).
# Usage: xvfb_drive.sh PENUMBRA_GAME OUT_DIR
set -u
exe=$1
dir=$2
if ! command -v xvfb-run >/dev/null || ! command -v xdotool >/dev/null; then
  if [[ -n ${CI:-} ]]; then # bootstrap installs both: in CI their absence is a broken setup
    echo "xvfb_drive: CI is set and xvfb-run or xdotool is not installed: failing" >&2
    exit 1
  fi
  echo "xvfb_drive: xvfb-run or xdotool not installed: skipping"
  exit 77
fi
mkdir -p "$dir"
rm -f "$dir/state.json" "$dir/game.log"
xvfb-run -a -s '-screen 0 1280x720x24' bash -c '
  exe=$1; dir=$2
  "$exe" --width 480 --height 270 --no-vsync --state-out "$dir/state.json" \
    --screenshot "$dir/last.png" > "$dir/game.log" 2>&1 &
  pid=$!
  wid=$(timeout 90 xdotool search --sync --onlyvisible --name "Penumbra" 2>/dev/null | head -n 1)
  if [[ -z "$wid" ]]; then echo "xvfb_drive: no game window appeared"; kill $pid; exit 2; fi
  sleep 4                                  # first frames: shaders compile, content loads
  xdotool mousemove --window "$wid" 240 135
  xdotool windowfocus --sync "$wid" 2>/dev/null || true
  xdotool keydown w
  sleep 1.5
  xdotool keyup w
  sleep 1
  kill -TERM $pid
  wait $pid
' _ "$exe" "$dir"
rc=$?
cat "$dir/game.log" | tail -n 5
if [[ $rc -ne 0 || ! -f "$dir/state.json" ]]; then
  echo "xvfb_drive: the game failed (rc $rc) or wrote no state"
  exit 1
fi
python3 - "$dir/state.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
d = s["distance_from_start"]
print(f"xvfb_drive: moved {d:.2f} m in {s['time']:.2f} s of play over {s['frames']} frames")
sys.exit(0 if d > 0.2 else 1)
PY
