# wait_bound PORT: waits (up to 30 s: sanitizer builds on a loaded machine
# start slowly) until something is bound to the UDP port; exits 1 if not.
# Sourced by the shell tests that start a receiving svs process.
wait_bound() {
  hex=$(printf '%04X' "$1")
  for _ in $(seq 300); do
    grep -qi ":$hex " /proc/net/udp /proc/net/udp6 2>/dev/null && return 0
    sleep 0.1
  done
  echo "FAIL: nothing bound UDP port $1 within 30 s"; exit 1
}
