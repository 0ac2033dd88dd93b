# Sourced by the examples' tests: free_port N prints a port that nobody listens on, with the
# next N - 1 free too, below the kernel's ephemeral range (outgoing connections take their
# ports from there, so a listener's port inside it can be taken before it binds).
free_port() {
  local count="${1:-3}" lo=32768 hi=60999
  read -r lo hi </proc/sys/net/ipv4/ip_local_port_range 2>/dev/null || true
  local top=$((lo - count)) bottom=20000
  ((top > bottom + 100)) || { bottom=$((hi + 1)); top=$((65535 - count)); }
  for p in $(shuf -i "$bottom-$top" -n 50); do
    local taken=0
    for ((q = p; q < p + count; ++q)); do (echo >"/dev/tcp/127.0.0.1/$q") 2>/dev/null && taken=1; done
    [[ $taken == 0 ]] && { echo "$p"; return 0; }
  done
  return 1
}
