#!/usr/bin/env bash
# The client's layers (client/CMakeLists.txt, docs/architecture.md): each folder includes only
# the folders listed after it (and itself). Above all, nothing in serve/, report/, plot/ or
# analysis/ includes commands/ or cli/: analysis, figures, report and dashboard sit below the
# commands. Usage: layers_test.sh SOURCE_DIR
set -euo pipefail
cd "$1/client"
declare -A allowed=(
  [output]=""
  [analysis]="output"
  [plot]="analysis output"
  [report]="plot analysis output"
  [remote]=""
  [certs]=""
  [netcdf]=""
  [design]="plot"
  [serve]="analysis design plot report remote output"
  [cli]="output"
  [commands]="cli output analysis design plot report remote certs netcdf serve"
  [programs]="cli commands"
)
bad=0
for folder in */; do
  folder=${folder%/}
  [ -n "${allowed[$folder]+x}" ] || { echo "FAIL: client/$folder has no place in the layers (add it here and to docs/architecture.md)"; bad=1; continue; }
  while IFS=: read -r file include; do
    dep=$(sed -E 's|#include "client/([^/]+)/.*|\1|' <<<"$include")
    [ "$dep" = "$folder" ] && continue
    if ! grep -qw -- "$dep" <<<"${allowed[$folder]}"; then
      echo "FAIL: client/$file includes client/$dep/ (client/$folder may include: ${allowed[$folder]:-only itself})"
      bad=1
    fi
  done < <(grep -rHoE '#include "client/[^/"]+/' --include='*.h' --include='*.cc' "$folder" || true)
done
[ "$bad" = 0 ] && echo "PASS: every client folder includes only the layers below it"
exit "$bad"
