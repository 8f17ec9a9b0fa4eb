#!/usr/bin/env bash
# README's gallery of the thesis figures (issue 14). It builds nothing: give it a built
# bps-workbench.
#
#   resources/gallery/make_gallery.sh BPS_WORKBENCH
#       makes every catalogue figure at the gallery's reduced size (FRACTION of every preset's
#       iterations, LONGER_FRACTION for the LONGER figures, RUNS runs, PNG scale 1), puts the PNGs into resources/gallery/ (the SVG,
#       PDF and CSV are not kept: `bps-workbench --figure ID --export DIR` makes them) and
#       replaces README.md's section between <!-- gallery:begin --> and <!-- gallery:end -->
#       with `bps-workbench --list-figures --markdown`.
#   resources/gallery/make_gallery.sh BPS_WORKBENCH --check DIR
#       makes the figures into DIR instead, checks that every catalogue figure's PNG, SVG, PDF
#       and CSV exist and are not empty, and that README's section equals the --markdown
#       output; exit 1 (with a diff) when not. CI runs this (.ci/run).
#
# FRACTION keeps the whole catalogue at about 3 minutes on a 2-core machine shared with other
# work (measured: 2 min 16 s, 2 min 9 s of CPU, on a quiet machine; the three N = 100
# particle figures 5.14-5.16 are 90 s of it, the four LONGER ones 28 s).
set -euo pipefail

FRACTION=0.03
RUNS=2
# The figures of the ballbot's samples run longer: its adaptive chain (50,000 iterations, a
# 5,000-iteration pre-run) at 3% has hardly started adapting and its last quarter was one
# point (375 equal samples in Fig. 5.32); at 10% it holds about 250 distinct points.
LONGER_FRACTION=0.1
LONGER=(fig-5.30 fig-5.31 fig-5.32 fig-5.33)

usage() {
  echo "usage: $0 BPS_WORKBENCH [--check DIR]" >&2
  exit 2
}

[[ $# -eq 1 || $# -eq 3 ]] || usage
workbench=$1
[[ -x "$workbench" ]] || { echo "$0: error: $workbench is not an executable" >&2; exit 2; }
mode=make
if [[ $# -eq 3 ]]; then
  [[ "$2" == --check ]] || usage
  mode=check
  out=$3
fi

here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
readme=$repo/README.md
begin='<!-- gallery:begin -->'
end='<!-- gallery:end -->'
grep -qxF "$begin" "$readme" && grep -qxF "$end" "$readme" ||
  { echo "$0: error: README.md has no '$begin' ... '$end' section" >&2; exit 1; }

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
if [[ $mode == make ]]; then out=$scratch/figures; fi

"$workbench" -platform offscreen --list-figures --markdown > "$scratch/section.md"
# The catalogue's ids, from the pictures the section shows.
mapfile -t ids < <(grep -o '](resources/gallery/[^)]*\.png)' "$scratch/section.md" |
                   sed 's|^](resources/gallery/||; s|\.png)$||')
[[ ${#ids[@]} -gt 0 ]] || { echo "$0: error: the --markdown output shows no figure" >&2; exit 1; }

shorter=()
for id in "${ids[@]}"; do
  [[ " ${LONGER[*]} " == *" $id "* ]] || shorter+=("$id")
done
make_figures() {  # FRACTION ID...
  local fraction=$1
  shift
  local list
  list=$(IFS=,; echo "$*")
  "$workbench" -platform offscreen --figure "$list" --fraction "$fraction" --runs "$RUNS" \
    --png-scale 1 --export "$out"
}
make_figures "$FRACTION" "${shorter[@]}"
make_figures "$LONGER_FRACTION" "${LONGER[@]}"

missing=0
for id in "${ids[@]}"; do
  for extension in png svg pdf csv; do
    if [[ ! -s "$out/$id.$extension" ]]; then
      echo "$0: error: $out/$id.$extension is missing or empty" >&2
      missing=1
    fi
  done
done
[[ $missing -eq 0 ]] || exit 1

# README with its section replaced by the --markdown output.
awk -v section="$scratch/section.md" -v begin="$begin" -v end="$end" '
  $0 == begin { print; while ((getline line < section) > 0) print line; skip = 1; next }
  $0 == end { skip = 0 }
  !skip { print }
' "$readme" > "$scratch/README.md"

if [[ $mode == check ]]; then
  if ! diff -u "$readme" "$scratch/README.md"; then
    echo "$0: error: README.md's gallery section differs from --list-figures --markdown;" \
         "run resources/gallery/make_gallery.sh $workbench" >&2
    exit 1
  fi
  echo "gallery: ${#ids[@]} figures made into $out, README's section is current"
  exit 0
fi

rm -f "$here"/*.png
for id in "${ids[@]}"; do cp "$out/$id.png" "$here/$id.png"; done
cp "$scratch/README.md" "$readme"
echo "gallery: ${#ids[@]} PNGs in $here ($(du -ch "$here"/*.png | tail -1 | cut -f1)), README.md updated"
