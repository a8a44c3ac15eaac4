#!/usr/bin/env bash
# Wall-clock time of `camstick reproduce` (the issue's targets: the oracle tables
# E1-E6 and U1 in <= 10 s, everything in <= 90 s on 2 cores), with the machine's load
# average before and after, since on a shared machine the wall time says little without it.
#   bench/time_reproduce.sh [BUILD_DIR] [--jobs N] [--all | --skip IDS]
# (--skip E2R: everything but the rendered hand-eye experiment, whose software rendering
# is most of the whole run.)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$here/build}
shift || true
only="--only E1,E2,E3,E4,E5,E6,U1"
extra=()
for a in "$@"; do
  case "$a" in --all) only="" ;; --skip | --skip=*) only="" skipping=1 ; extra+=("$a") ;; *) extra+=("$a") ;; esac
done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"
start=$(date +%s.%N)
# shellcheck disable=SC2086
"$build/cli/camstick" reproduce $only --no-figures --quiet --out "$out" "${extra[@]}" >/dev/null
end=$(date +%s.%N)
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
label=${only:-(all)}
[[ -n ${skipping:-} ]] && label="(all but the skipped)"
echo "camstick reproduce $label ${extra[*]}: $(echo "$end - $start" | bc) s wall"
