# energy.gp: the energy history of a grainbridge run, from its energy.csv.
# Top panel: kinetic T, potential U, external work W_ext and the balance T + U - W_ext against
# time (for a coupled run also the DE, FE and overlap parts, dashed). Bottom panel: the drift of
# the balance, (T + U - W_ext) - (T + U - W_ext)_0, relative to max |T + U|, the number that
# summary.json reports as max_relative_energy_error: a conservative integrator keeps it small.
#
# This file is the template, tools/energy.gp in the grainbridge sources: grainbridge::io::EnergyPlot
# copies it into an output directory as energy.gp, after a few settings lines, and runs it there.
# Edit that copy and re-run it in the output directory:
#     cd OUTDIR && gnuplot energy.gp
#
# Settings (defaults below; the copy sets them in its first lines):
#   title   scene title, first line of the figure title
#   table   the energy table
#   output  the PNG written

if (!exists("title"))  title = ''
if (!exists("table"))  table = 'energy.csv'
if (!exists("output")) output = 'energy.png'

set datafile separator ','
set datafile columnheaders
# Columns: 1 step, 2 time, 3 kinetic, 4 potential, 5 external_work, 6 total, then (coupled runs)
# the parts kinetic_de, potential_de, kinetic_fe, potential_fe, overlap_de, overlap_fe, constraint.
stats table using 2 nooutput
rows = STATS_records
if (rows < 1) {
  print "energy.gp: ", table, " has no rows"
  exit status 1
}
t_end = STATS_max
stats table using (abs($3 + $4)) nooutput
mech_max = STATS_max > 0 ? STATS_max : 1.0
stats table using 6 every ::0::0 nooutput
balance0 = STATS_min
stats table nooutput
columns = STATS_columns

if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
  set terminal pngcairo size 1000, 800 enhanced font 'Sans,10'
} else {
  set terminal png size 1000, 800
}
set output output
set multiplot layout 2, 1 title sprintf("%s\nenergy history, %d steps written, t_{end} = %g", title, rows, t_end)

set key outside right top
set grid
set ylabel 'energy [J]'
set format y '%.2te%+03T'
set xlabel 't'
if (columns > 6) {
  plot table using 2:3 with lines lw 2 title 'kinetic T', \
       '' using 2:4 with lines lw 2 title 'potential U', \
       '' using 2:5 with lines lw 2 title 'external work W_{ext}', \
       '' using 2:6 with lines lw 2 lc rgb 'black' title 'T + U - W_{ext}', \
       for [c = 7:columns] '' using 2:c with lines dt 2 title columnheader(c) noenhanced
} else {
  plot table using 2:3 with lines lw 2 title 'kinetic T', \
       '' using 2:4 with lines lw 2 title 'potential U', \
       '' using 2:5 with lines lw 2 title 'external work W_{ext}', \
       '' using 2:6 with lines lw 2 lc rgb 'black' title 'T + U - W_{ext}'
}

set ylabel 'drift / max |T + U|'
plot table using 2:(($6 - balance0) / mech_max) with lines lw 2 lc rgb 'dark-red' title 'energy balance drift'
unset multiplot
