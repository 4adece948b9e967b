#!/usr/bin/env bash
# tools/plot_displacement.sh OUTDIR [TITLE]
#   displacement.png of an existing output directory: axial displacement, transverse displacement
#   and rotation against x0 of the last step in OUTDIR/particles.csv and/or OUTDIR/nodes.csv.
#   Writes OUTDIR/displacement.gp (the settings, then the template tools/displacement.gp, the same
#   script grainbridge::io::DisplacementPlot writes) and runs gnuplot in OUTDIR; re-run an edited
#   script with: cd OUTDIR && gnuplot displacement.gp
#   TITLE defaults to the "title" of OUTDIR/summary.json (else none).
#   Exit codes: 0 plotted; 2 bad arguments or no table to plot; 3 gnuplot missing or failed.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
template="$here/displacement.gp"

fail() { echo "plot_displacement.sh: $2" >&2; exit "$1"; }

[ $# -ge 1 ] && [ $# -le 2 ] || { sed -n '2,9p' "$0" >&2; exit 2; }
outdir="$1"
[ -d "$outdir" ] || fail 2 "output directory '$outdir' does not exist"
[ -r "$template" ] || fail 2 "template $template is missing"

if [ $# -ge 2 ]; then
  title="$2"
elif [ -r "$outdir/summary.json" ] && command -v python3 >/dev/null; then
  title="$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1])).get("title", ""))' \
             "$outdir/summary.json" 2>/dev/null || true)"
else
  title=""
fi

# a table is plotted if present; it must be a point table of a run with at least one row
table() {  # table FILE HEADER -> prints FILE if present and valid
  local file="$1" header="$2" first
  [ -e "$outdir/$file" ] || return 0
  first="$(head -n 1 "$outdir/$file" | tr -d '\r')"
  [ "$first" = "$header" ] ||
    fail 2 "$outdir/$file is not a point table of a run: header '$first', expected '$header'"
  [ -n "$(tail -n +2 "$outdir/$file" | tr -d ' \t\r\n' | head -c 1)" ] ||
    fail 2 "$outdir/$file has a header but no rows"
  echo "$file"
}
particles="$(table particles.csv step,time,id,x0,qx,qy,omega,fx,fy,moment,role)"
nodes="$(table nodes.csv step,time,id,x0,u,v,theta,fu,fv,ftheta,role)"
[ -n "$particles$nodes" ] || fail 2 "'$outdir' has neither particles.csv nor nodes.csv, nothing to plot"

command -v gnuplot >/dev/null ||
  fail 3 "gnuplot not found on PATH (Debian: apt-get install gnuplot-nox); no displacement.png written"

# settings lines as DisplacementPlot writes them: gnuplot single-quoted strings (' doubled)
title="${title//$'\n'/ }"
title="${title//$'\r'/ }"
q="'"
{
  echo "# displacement.gp: written by grainbridge (tools/plot_displacement.sh) from the"
  echo "# template tools/displacement.gp. Edit and re-run it in this directory: gnuplot displacement.gp"
  echo "title = '${title//$q/$q$q}'"
  echo "particles = '$particles'"
  echo "nodes = '$nodes'"
  echo "output = 'displacement.png'"
  echo
  cat "$template"
} > "$outdir/displacement.gp"

rm -f "$outdir/displacement.png" "$outdir/displacement_particles.dat" "$outdir/displacement_nodes.dat"
if ! (cd "$outdir" && gnuplot displacement.gp); then
  rm -f "$outdir/displacement.png"
  fail 3 "gnuplot failed on $outdir/displacement.gp"
fi
[ -s "$outdir/displacement.png" ] || fail 3 "gnuplot ran $outdir/displacement.gp but wrote no displacement.png"
echo "plot_displacement.sh: wrote $outdir/displacement.png"
