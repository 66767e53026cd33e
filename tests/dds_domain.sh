# dds_domain NAME: the DDS domain tests/dds_domains.txt assigns to NAME (sourced by scripts).
dds_domain() {
  local d
  d=$(awk -v n="$1" '$1 == n {print $2}' "$(dirname "${BASH_SOURCE[0]}")/dds_domains.txt")
  [ -n "$d" ] || { echo "no DDS domain for $1 in tests/dds_domains.txt" >&2; return 1; }
  echo "$d"
}
