#!/usr/bin/env bash
# Drives the real penumbra-view window under Xvfb: a left-button drag with xdotool (XTEST events,
# as a person's mouse) to the right of the overlay, then SIGTERM; the --state-out file must show
# the orbit turned away from the framed view, and the screenshot at exit must differ from the
# framed view's.
# Exits 77 (ctest: skipped) when xvfb-run or xdotool is missing, 1 in CI (CI set).
# Usage: xvfb_drag.sh PENUMBRA_VIEW MODEL OUT_DIR
set -u
exe=$1
model=$2
dir=$3
if ! command -v xvfb-run >/dev/null || ! command -v xdotool >/dev/null; then
  if [[ -n ${CI:-} ]]; then
    echo "xvfb_drag: CI is set and xvfb-run or xdotool is not installed: failing" >&2
    exit 1
  fi
  echo "xvfb_drag: xvfb-run or xdotool not installed: skipping"
  exit 77
fi
mkdir -p "$dir"
rm -f "$dir/state.json" "$dir/view.log" "$dir/dragged.png" "$dir/framed.png"
"$exe" "$model" --headless --size 960 540 --frames 2 --quiet --screenshot "$dir/framed.png" ||
  { echo "xvfb_drag: the headless framed view failed"; exit 1; }
xvfb-run -a -s '-screen 0 1280x720x24' bash -c '
  exe=$1; model=$2; dir=$3
  "$exe" "$model" --size 960 540 --no-vsync --state-out "$dir/state.json" \
    --screenshot "$dir/dragged.png" > "$dir/view.log" 2>&1 &
  pid=$!
  wid=$(timeout 90 xdotool search --sync --onlyvisible --name "Penumbra viewer" 2>/dev/null | head -n 1)
  if [[ -z "$wid" ]]; then echo "xvfb_drag: no viewer window appeared"; kill $pid; exit 2; fi
  sleep 4                                  # first frames: shaders compile, the model loads
  xdotool mousemove --window "$wid" 640 300
  sleep 0.5
  xdotool mousedown 1
  for x in 660 680 700 720 740 760 780 800; do
    xdotool mousemove --window "$wid" $x 310
    sleep 0.25
  done
  xdotool mouseup 1
  sleep 1.5
  kill -TERM $pid
  wait $pid
' _ "$exe" "$model" "$dir"
rc=$?
tail -n 5 "$dir/view.log"
if [[ $rc -ne 0 || ! -f "$dir/state.json" ]]; then
  echo "xvfb_drag: the viewer failed (rc $rc) or wrote no state"
  exit 1
fi
python3 - "$dir" <<'PY'
import json, sys, subprocess
d = sys.argv[1]
s = json.load(open(f"{d}/state.json"))
turn = abs(s["orbit"]["yaw"] - s["home"]["yaw"])
print(f"xvfb_drag: the drag turned the orbit by {turn:.3f} rad over {s['frames']} frames")
# The window's last frame against the framed view (ImageMagick's compare: differing pixels).
out = subprocess.run(["compare", "-metric", "AE", "-fuzz", "8%", f"{d}/framed.png",
                      f"{d}/dragged.png", "null:"], capture_output=True, text=True)
differ = float(out.stderr.split()[0]) if out.stderr.strip() else -1
print(f"xvfb_drag: {differ:.0f} pixels differ from the framed view")
sys.exit(0 if turn > 0.05 and differ > 1000 else 1)
PY
