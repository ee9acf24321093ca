#!/bin/sh
# The demo's keys through real X events (issue 5: an automated keyboard test). Run under xvfb-run:
#   keyboard_test.sh DEMO SCENE
# Starts shclip-demo (ltc, no panel, interactive), waits until it prints "window ready", presses
# Right, Right, Up and M with xdotool (XTEST: what a keyboard does), then holds Escape until the
# demo exits, and checks the summary it prints when its window closes: yaw +10 degrees (5 per
# Right), pitch +5 (5 per Up) and the method after ltc in the M cycle, arvo.
# Each key is held 0.15 s: longer than a frame (Dear ImGui 1.86 sees a key only if a frame polls it
# down), shorter than its key-repeat delay (0.25 s). Escape is held until the exit because M's
# shader compilation (seconds) blocks the frames in between.
set -eu
demo=$1
scene=$2
output=$(mktemp)
trap 'rm -f "$output"' EXIT
"$demo" "$scene" --size 64x36 --method ltc --no-panel >"$output" 2>&1 &
pid=$!
waited=0
until grep -q 'window ready' "$output"; do
  if ! kill -0 "$pid" 2>/dev/null || [ "$waited" -ge 240 ]; then
    echo "keyboard_test: the demo's window did not become ready"; cat "$output"; kill "$pid" 2>/dev/null; exit 1
  fi
  sleep 0.5
  waited=$((waited + 1))
done
window=$(xdotool search --name '^shclip-demo' | head -n 1)
xdotool windowfocus --sync "$window"
for key in Right Right Up m; do
  xdotool keydown "$key"
  sleep 0.15
  xdotool keyup "$key"
  sleep 0.3
done
xdotool keydown Escape
waited=0
while kill -0 "$pid" 2>/dev/null && [ "$waited" -lt 240 ]; do
  sleep 0.5
  waited=$((waited + 1))
done
xdotool keyup Escape
status=0
if kill -0 "$pid" 2>/dev/null; then
  kill "$pid"; echo "keyboard_test: Escape did not close the demo"; cat "$output"; exit 1
fi
wait "$pid" || status=$?
cat "$output"
[ "$status" -eq 0 ] || { echo "keyboard_test: the demo exited with $status"; exit 1; }
grep -q 'method arvo' "$output" || { echo "keyboard_test: M did not switch ltc to arvo"; exit 1; }
grep -q 'yaw=10.0000 pitch=5.0000' "$output" || { echo "keyboard_test: the arrows did not orbit by (10, 5)"; exit 1; }
echo "keyboard_test: passed"
