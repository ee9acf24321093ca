#!/bin/sh
# The demo's keys and panel through real X events (issue 5: automated keyboard and panel tests).
# Run under xvfb-run:
#   real_input_test.sh DEMO SCENE [OPTION...]
# (OPTIONs are passed to the demo, e.g. --backend vulkan.)
# Starts shclip-demo (ltc, 256 x 128, the panel shown, interactive), waits until it prints "window
# ready", then with xdotool (XTEST: what a mouse and a keyboard do): clicks the left end of the
# panel's exposure slider (window pixel (15, 87), its third row, measured on a screenshot; the
# panel's layout does not depend on the window size), presses Right, Right, Up and M, holds Escape
# until the demo exits, and checks the summary it prints when its window closes: exposure at the
# slider's minimum (-8 stops; at most -7.5 within the grab's width), yaw +10 degrees (5 per Right),
# pitch +5 (5 per Up) and the method after ltc in the M cycle, arvo.
# Each key and the button are held 0.2 s: longer than a frame (~50 ms here; Dear ImGui 1.86 sees an
# input only if a frame polls it down), shorter than its key-repeat delay (0.25 s). Escape is held
# until the exit because M's shader compilation (seconds) blocks the frames in between.
set -eu
demo=$1
scene=$2
shift 2
output=$(mktemp)
trap 'rm -f "$output"' EXIT
"$demo" "$scene" --size 256x128 --method ltc "$@" >"$output" 2>&1 &
pid=$!
waited=0
until grep -q 'window ready' "$output"; do
  if ! kill -0 "$pid" 2>/dev/null || [ "$waited" -ge 240 ]; then
    echo "real_input_test: the demo's window did not become ready"; cat "$output"; kill "$pid" 2>/dev/null; exit 1
  fi
  sleep 0.5
  waited=$((waited + 1))
done
window=$(xdotool search --name '^shclip-demo' | head -n 1)
xdotool windowfocus --sync "$window"
xdotool mousemove --window "$window" 15 87
sleep 0.3
xdotool mousedown 1
sleep 0.2
xdotool mouseup 1
xdotool mousemove --window "$window" 250 120  # off the panel
sleep 0.3
for key in Right Right Up m; do
  xdotool keydown "$key"
  sleep 0.2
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
  kill "$pid"; echo "real_input_test: Escape did not close the demo"; cat "$output"; exit 1
fi
wait "$pid" || status=$?
cat "$output"
[ "$status" -eq 0 ] || { echo "real_input_test: the demo exited with $status"; exit 1; }
grep -q 'method arvo' "$output" || { echo "real_input_test: M did not switch ltc to arvo"; exit 1; }
grep -q 'yaw=10.0000 pitch=5.0000' "$output" || { echo "real_input_test: the arrows did not orbit by (10, 5)"; exit 1; }
exposure=$(sed -n 's/.*exposure=\([-0-9.]*\).*/\1/p' "$output" | tail -n 1)
awk -v e="$exposure" 'BEGIN { exit !(e != "" && e <= -7.5) }' ||
  { echo "real_input_test: the click on the exposure slider's left end gave exposure '$exposure'"; exit 1; }
echo "real_input_test: passed"
