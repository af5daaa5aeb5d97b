#!/usr/bin/env bash
# Shader hot reload in a real window under Xvfb: starts penumbra-flythrough --window or
# penumbra-game on a copy of the shaders, waits for its window, then (1) replaces forward.frag by
# a version whose output is pure red, written to a new file and moved over the old one as editors
# do, (2) after two seconds replaces it by a version that does not compile, then stops the
# program with SIGTERM. Passes when the last frame (--screenshot at exit) is red: the good edit
# showed and the broken one kept it; and when the log names forward.frag with a line number.
# Exits 77 (ctest: skipped) without xvfb-run or xdotool, 1 in CI (CI set).
# Usage: xvfb_reload.sh flythrough|game EXE CONTENT_SRC OUT_DIR [extra program arguments...]
set -u
kind=$1 exe=$2 src=$3 dir=$4
shift 4
if ! command -v xvfb-run >/dev/null || ! command -v xdotool >/dev/null; then
  if [[ -n ${CI:-} ]]; then # bootstrap installs both: in CI their absence is a broken setup
    echo "xvfb_reload: CI is set and xvfb-run or xdotool is not installed: failing" >&2
    exit 1
  fi
  echo "xvfb_reload: xvfb-run or xdotool not installed: skipping"
  exit 77
fi
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$dir" && mkdir -p "$dir/content"
cp -r "$src/shaders" "$dir/content/shaders"
frag="$dir/content/shaders/forward.frag"
case $kind in
  flythrough) args=(--window --size 320 240 --frames 1000000 --warmup 0 --no-progress
                    --content "$dir/content" --screenshot "$dir/last.png" "$@") ;;
  game) args=(--width 320 --height 240 --no-vsync --render-scale 1 --shaders "$dir/content/shaders"
              --screenshot "$dir/last.png" "$@") ;;
  *) echo "xvfb_reload: unknown kind $kind"; exit 2 ;;
esac
xvfb-run -a -s '-screen 0 1280x720x24' bash -c '
  frag=$1 dir=$2; shift 2
  "$@" > "$dir/run.log" 2>&1 &
  pid=$!
  wid=$(timeout 90 xdotool search --sync --onlyvisible --name "Penumbra" 2>/dev/null | head -n 1)
  if [[ -z "$wid" ]]; then echo "xvfb_reload: no window appeared"; kill $pid; exit 2; fi
  sleep 3 # first frames: shaders compile, content loads
  # main() begins with the red output: every shaded pixel turns pure red.
  sed "0,/void main() *{/s//void main() {\n    o_color = vec4(1.0, 0.0, 0.0, 1.0);\n    return;/" \
    "$frag" > "$frag.new" && mv "$frag.new" "$frag"
  date +%s.%N > "$dir/edit_time"
  sleep 2
  { cat "$frag"; echo "this is not glsl;"; } > "$frag.new" && mv "$frag.new" "$frag"
  sleep 2
  kill -TERM $pid
  wait $pid
' _ "$frag" "$dir" "$exe" "${args[@]}"
rc=$?
tail -n 5 "$dir/run.log"
if [[ $rc -ne 0 || ! -f "$dir/last.png" ]]; then
  echo "xvfb_reload: $kind failed (rc $rc) or wrote no screenshot"
  exit 1
fi
red=$(python3 "$here/png_stats.py" "$dir/last.png")
echo "xvfb_reload: $kind: red fraction of the last frame $red"
if ! grep -q "forward.frag:[0-9]" "$dir/run.log"; then
  echo "xvfb_reload: the broken edit was not reported with file:line"
  exit 1
fi
python3 -c "import sys; sys.exit(0 if float('$red') > 0.2 else 1)" || {
  echo "xvfb_reload: the edit did not show (or the broken one replaced it)"; exit 1; }
