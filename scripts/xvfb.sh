# Sourced: start_xvfb LOG starts an Xvfb server on a free-looking display (1920x1080x24), points
# DISPLAY at it, waits for its socket, and stops it when the shell exits (the caller's EXIT trap
# runs `kill $xvfb`; set one that also does the caller's own cleanup if it needs one).
start_xvfb() {
  local log=$1
  local display=":$((90 + RANDOM % 400))"
  Xvfb "$display" -screen 0 1920x1080x24 -nolisten tcp > "$log" 2>&1 &
  xvfb=$!
  export DISPLAY="$display"
  for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X${display#:}" ] && break; sleep 0.1; done
}
