#!/usr/bin/env bash
# The interactive viewer driven by real X key events (xdotool, under xvfb-run):
#   run_interactive_keys.sh HCUT_VIEW MODEL OUTDIR
# 1. Five quick taps of S (press and release back to back, as a short tap arrives) save five
#    screenshots: every tap counts, and no save overwrites another (hcut-view.png, -2 .. -5).
# 2. Ctrl+O opens the file browser without toggling the projection: a screenshot before and one
#    after (browser closed with Esc) are the same picture.
# Exit 0 on success, 1 with a message.
set -u
view=$1 model=$2 out=$3
rm -rf "$out" && mkdir -p "$out" && cd "$out" || exit 1
fail() { echo "interactive keys: FAIL: $*" >&2; [ -n "${pid:-}" ] && kill "$pid" 2>/dev/null; exit 1; }

# Without the shared models: the viewer's built-in model.
if [ -f "$model" ]; then mesh=("$model"); else echo "interactive keys: '$model' absent: built-in model"; mesh=(); fi
"$view" "${mesh[@]}" --source 0 >viewer.log 2>&1 &
pid=$!
win=$(timeout 60 xdotool search --sync --name '^hcut-view$' | head -1) || fail "no hcut-view window"
xdotool windowfocus --sync "$win" 2>/dev/null || true
xdotool mousemove --window "$win" 5 5  # over no view: no pick, no drag

count() { ls hcut-view*.png 2>/dev/null | wc -l; }
# Waits until N screenshots exist (each save takes a frame or two).
wait_for() { for _ in $(seq 1 "${2:-300}"); do [ "$(count)" -ge "$1" ] && return 0; sleep 0.1; done; return 1; }
shot() { local before; before=$(count); xdotool key s; wait_for $((before + 1)) || fail "S saved no screenshot"; }

# The model and its field are loaded once two screenshots a second apart are the same picture.
shot
for _ in $(seq 1 30); do
  sleep 1
  shot
  a=$(ls -t hcut-view*.png | sed -n 1p) b=$(ls -t hcut-view*.png | sed -n 2p)
  cmp -s "$a" "$b" && break
done
cmp -s "$a" "$b" || fail "the picture never settled"
rm -f hcut-view*.png

# 1. Five short taps.
xdotool key --delay 40 s s s s s
wait_for 5
sleep 0.5
n=$(count)
[ "$n" -eq 5 ] || fail "5 taps of S saved $n screenshots: $(ls hcut-view*.png 2>/dev/null | tr '\n' ' ')"
for f in hcut-view.png hcut-view-2.png hcut-view-3.png hcut-view-4.png hcut-view-5.png; do
  [ -s "$f" ] || fail "missing $f"
done
echo "interactive keys: 5 taps -> 5 screenshots (hcut-view.png .. hcut-view-5.png)"
rm -f hcut-view*.png

# 2. Ctrl+O: browser, not orthographic.
shot
before=$(ls hcut-view*.png)
xdotool key ctrl+o
sleep 1
xdotool key Escape
# The browser takes the keyboard while open: S saves nothing until Esc has reached it (on a slow
# machine it may open after the first Esc).
saved=0
for _ in 1 2 3 4 5; do
  n=$(count)
  xdotool key s
  if wait_for $((n + 1)) 50; then saved=1; break; fi
  xdotool key Escape
done
[ "$saved" -eq 1 ] || fail "no screenshot after Ctrl+O and Esc (is the browser still open?)"
after=$(ls -t hcut-view*.png | sed -n 1p)
cmp -s "$before" "$after" || fail "the picture changed after Ctrl+O (the projection was toggled)"
echo "interactive keys: Ctrl+O leaves the projection alone"
kill "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
exit 0
