# displacement.gp: the displacement profile of a grainbridge run, like Fig. 5 of the seed paper.
# Three stacked panels against the reference position x0: axial displacement, transverse
# displacement and rotation, of the last step written to particles.csv (DE particles, markers)
# and to nodes.csv (FE nodes, a line with markers), in one figure: displacement.png.
#
# This file is the template, tools/displacement.gp in the grainbridge sources. Both
# grainbridge::io::DisplacementPlot and tools/plot_displacement.sh copy it into an output directory
# as displacement.gp, after a few settings lines, and run it there. Edit that copy and re-run it
# in the output directory:
#     cd OUTDIR && gnuplot displacement.gp
#
# Settings (defaults below; the copy sets them in its first lines):
#   title      scene title, first line of the figure title
#   particles  the DE table ('' when the run has none)
#   nodes      the FE table ('' when the run has none)
#   output     the PNG written
# The last step of each table is extracted to displacement_particles.dat and
# displacement_nodes.dat (x0, three displacements, role), and the plot is made from those.

if (!exists("title"))     title = ''
if (!exists("particles")) particles = 'particles.csv'
if (!exists("nodes"))     nodes = 'nodes.csv'
if (!exists("output"))    output = 'displacement.png'
if (strlen(particles) == 0 && strlen(nodes) == 0) {
  print "displacement.gp: neither a particle nor a node table to plot"
  exit status 1
}

# ---- extract the last step of each table ----------------------------------------------------
# Columns of both tables: 1 step, 2 time, 3 id, 4 x0, 5-7 displacements (axial, transverse,
# rotation), 8-10 internal forces, 11 role (free, prescribed or ghost).
set datafile separator comma
set datafile columnheaders

# extract(table, dat): last step and time of table -> last_step, last_time; the rows of that step
# -> dat as "x0 axial transverse rotation role"; how many rows of each role -> n_free,
# n_prescribed, n_ghost and the roles present -> roles.
extract = 'last_step = NaN; \
  stats table using (last_step = $1, last_time = $2) nooutput; \
  if (last_step != last_step) { \
    print sprintf("displacement.gp: no readable rows in %s", table); exit status 1 \
  }; \
  set print dat; \
  print sprintf("# %s, step %d, t = %.17g: x0 axial transverse rotation role", table, last_step, last_time); \
  unset print; \
  set table dat append; \
  plot table using 4:5:6:7:(strcol(11)) with table if ($1 == last_step); \
  unset table; \
  n_free = 0; n_prescribed = 0; n_ghost = 0; \
  stats table using ($1 != last_step ? 0 : \
                     strcol(11) eq "ghost" ? (n_ghost = n_ghost + 1) : \
                     strcol(11) eq "prescribed" ? (n_prescribed = n_prescribed + 1) : \
                     (n_free = n_free + 1)) nooutput; \
  roles = (n_free ? "free " : "") . (n_prescribed ? "prescribed " : "") . (n_ghost ? "ghost" : "")'

particle_data = 'displacement_particles.dat'; particle_roles = ''
node_data = 'displacement_nodes.dat';         node_roles = ''
if (strlen(particles) > 0) {
  table = particles; dat = particle_data
  eval extract
  particle_step = last_step; particle_time = last_time; particle_roles = roles
}
if (strlen(nodes) > 0) {
  table = nodes; dat = node_data
  eval extract
  node_step = last_step; node_time = last_time; node_roles = roles
}

# second line of the title: the step shown (and its time: s, or pseudo-time in static runs)
if (strlen(particles) > 0 && strlen(nodes) > 0 && \
    (particle_step != node_step || particle_time != node_time)) {
  when = sprintf("particles: step %d, t = %g;  nodes: step %d, t = %g", \
                 particle_step, particle_time, node_step, node_time)
} else {
  when = strlen(particles) > 0 ? sprintf("step %d, t = %g", particle_step, particle_time) \
                               : sprintf("step %d, t = %g", node_step, node_time)
}

# ---- the figure -------------------------------------------------------------------------------
set datafile separator whitespace
set datafile nocolumnheaders
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
  set terminal pngcairo size 1000,1100 font 'DejaVu Sans,11'
  set encoding utf8
  micro = 'µ'
} else {
  set terminal png size 1000,1100
  micro = 'u'
}
set output output

# units: every axis in m (or rad) with the SI prefix of its largest |value|, e.g. nm
# largest: the largest |value| in column c of the extracted data -> m
largest = 'm = 0; \
  if (strlen(particles) > 0) { stats particle_data using (abs(column(c))) nooutput; m = STATS_max }; \
  if (strlen(nodes) > 0) { stats node_data using (abs(column(c))) nooutput; m = STATS_max > m ? STATS_max : m }'
exponent(m) = m > 0 ? 3 * floor(log10(m) / 3) : 0
prefix(e) = e == -15 ? 'f' : e == -12 ? 'p' : e == -9 ? 'n' : e == -6 ? micro : e == -3 ? 'm' : \
            e == 0 ? '' : e == 3 ? 'k' : sprintf('10^{%d} ', e)
c = 1; eval largest; ex = exponent(m); sx = 10.0**ex

# styles: particles by role (markers only), FE nodes (line with markers)
set style line 1 pt 7  ps 1.3 lc rgb '#1f77b4'        # free particle
set style line 2 pt 5  ps 1.3 lc rgb '#17becf'        # prescribed particle
set style line 3 pt 9  ps 1.6 lc rgb '#ff7f0e'        # ghost particle
set style line 4 pt 13 ps 1.2 lc rgb '#2ca02c' lw 2   # FE node (free) and the mesh line
set style line 5 pt 12 ps 2.0 lc rgb '#d62728' lw 2   # prescribed FE node
particle_style(r) = r eq 'ghost' ? 3 : r eq 'prescribed' ? 2 : 1
particle_label(r) = r eq 'ghost' ? 'ghost particles' : r eq 'prescribed' ? 'prescribed particles' : 'particles'
node_style(r) = r eq 'prescribed' ? 5 : 4
node_label(r) = r eq 'prescribed' ? 'prescribed FE nodes' : 'FE nodes'

set grid
set offsets graph 0.03, graph 0.03, graph 0.08, graph 0.08   # markers clear of the frame
set key outside right top vertical Left reverse samplen 2

# one panel: column c of the extracted data, in units of 10^e (s = 10^e), against x0; the
# particles by role, then the FE mesh line (no key entry) and the nodes by role; only the
# tables the run has. label: the y label, with %s for the unit prefix.
particle_plots = 'for [r in particle_roles] particle_data \
                    using ($1 / sx):(strcol(5) eq r ? column(c) / s : NaN) \
                    with points ls particle_style(r) title particle_label(r)'
node_plots = 'node_data using ($1 / sx):(column(c) / s) with lines ls 4 notitle, \
              for [r in node_roles] node_data using ($1 / sx):(strcol(5) eq r ? column(c) / s : NaN) \
                with points ls node_style(r) title node_label(r)'
plots = strlen(particles) == 0 ? node_plots : strlen(nodes) == 0 ? particle_plots \
                                            : particle_plots . ', ' . node_plots
panel = 'eval largest; e = exponent(m); s = 10.0**e; \
  set ylabel sprintf(label, prefix(e)); \
  plot ' . plots

set multiplot layout 3,1 margins 0.11,0.77,0.07,0.9 spacing 0,0.05 \
    title title . "\n" . when noenhanced font ',13'
set format x ''
c = 2; label = "axial displacement\nq_x, u [%sm]";          eval panel
set key off
c = 3; label = "transverse displacement\nq_y, v [%sm]";     eval panel
set format x '%g'
set xlabel sprintf('reference position x_0 [%sm]', prefix(ex))
c = 4; label = "rotation\nomega, theta [%srad]";           eval panel
unset multiplot
unset output
