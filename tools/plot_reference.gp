# plot_reference.gp: the coupled model against the full-DE reference (docs/verification.md,
# "Coupled model against a full-DE reference"). Reads the CSVs that coupling_reference_test writes
# when GB_REFERENCE_OUT is set, and draws into docs/images/:
#   reference_seed_axial.png, reference_seed_transverse.png,
#   reference_long_axial.png, reference_long_transverse.png   error profiles, per calibration
#   reference_seed_profiles.png                                 displacements like the seed's Fig. 5
# usage (from the repository root):
#   GB_REFERENCE_OUT=out/reference build/tests/coupling_reference_test
#   gnuplot -e "dir='out/reference'" tools/plot_reference.gp
# Settings: dir (the CSV directory, default out/reference), images (default docs/images).
#
# CSV columns: <case>_<strategy>_<calibration>_<section>.csv: kind (0 particle of the DE window,
# 1 FE node), x, u, v, theta, e_u, e_v, e_theta with e = (coupled - reference) / (the reference's
# largest |component| over the window); <case>_reference_<last particle>.csv: x, u, v, theta.
# Combinations the calibration refuses (Volume Fraction on the contact disc, Homogenized on the
# square) or that did not converge (Arlequin-Penalty, long transverse) have no file and are
# skipped.

if (!exists("dir")) dir = 'out/reference'
if (!exists("images")) images = 'docs/images'
set datafile separator comma
d = 0.9995e-3   # particle spacing, m

strategies = "bs arl pen if"
strategyTitle(s) = s eq "bs" ? "Bridging Scale" : s eq "arl" ? "Arlequin, multipliers" : \
                   s eq "pen" ? "Arlequin, penalty" : "Interface"
strategyColor(s) = s eq "bs" ? 0x1f5fbf : s eq "arl" ? 0xd62728 : s eq "pen" ? 0xff9f1a : 0x2ca02c
strategyPoint(s) = s eq "bs" ? 7 : s eq "arl" ? 5 : s eq "pen" ? 9 : 13
strategyDash(s)  = s eq "pen" ? 2 : 1
panels = "none_disc hom_disc none_square vf_square"
panelTitle(p) = p eq "none_disc" ? "None, contact disc (r = 11 um)" : \
                p eq "hom_disc" ? "Homogenized, contact disc" : \
                p eq "none_square" ? "None, grain square (1 mm)" : "Volume Fraction, grain square"
file(c, s, p) = sprintf("%s/%s_%s_%s.csv", dir, c, s, p)
exists_file(f) = system(sprintf("test -r '%s' && echo 1 || echo 0", f)) + 0

# regions(a, b, c) in particle spacings: dotted lines at the mesh start a (also the Arlequin overlap
# start), the ghost start b (Bridging Scale) and the end of the window c (the Interface node).
regions = 'unset arrow; \
  set arrow 1 from first ra*d*1e3, graph 0 to first ra*d*1e3, graph 1 nohead dt 3 lc rgb "gray40"; \
  set arrow 2 from first rb*d*1e3, graph 0 to first rb*d*1e3, graph 1 nohead dt 3 lc rgb "gray70"; \
  set arrow 3 from first rc*d*1e3, graph 0 to first rc*d*1e3, graph 1 nohead dt 3 lc rgb "gray40"'

# errorPanel: one calibration panel p of the error column col (6 e_u, 7 e_v, 8 e_theta) for case
# c; particles as points on a line, FE nodes as open symbols on a dashed line; the key in the first
# panel only. The plot command is assembled from the files that exist.
errorPanel = 'set title panelTitle(p); cmd = ""; \
  if (p eq "none_disc" && col != 8) { set key bottom left } else { unset key }; \
  do for [s in strategies] { f = file(c, s, p); if (exists_file(f)) { \
    cmd = cmd . sprintf("\"%s\" using ($1 == 0 ? $2*1e3 : 1/0):%d with linespoints pt %d ps 0.8 lw 1.5 dt %d lc rgb \"#%06x\" title \"%s\", ", \
                        f, col, strategyPoint(s), strategyDash(s), strategyColor(s), strategyTitle(s)); \
    cmd = cmd . sprintf("\"%s\" using ($1 == 1 ? $2*1e3 : 1/0):%d with linespoints pt %d ps 1.2 lw 1 dt 4 lc rgb \"#%06x\" notitle, ", \
                        f, col, strategyPoint(s) - 1, strategyColor(s)) } }; \
  eval("plot " . cmd[1:strlen(cmd) - 2])'

set terminal pngcairo size 1600,480 font "DejaVu Sans,10"
set grid
set key bottom left font ",9" samplen 2
set xlabel 'x [mm]'

do for [c in "seed_axial long_axial"] {
  set output sprintf('%s/reference_%s.png', images, c)
  if (c eq "seed_axial") { ra = 4; rb = 6; rc = 10; set xrange [0:18.5*d*1e3] } else { ra = 40; rb = 60; rc = 100; set xrange [0:200*d*1e3] }
  @regions
  set multiplot layout 1,4 title sprintf("%s, axial end force: (u - u_{ref}) / max_{window}|u_{ref}|;  points: particles, open symbols: FE nodes;  dotted: a, b, c", \
      c eq "seed_axial" ? "Seed layout (11 particles, elements of 2d)" : "Long chain (101 particles of 1001, elements of 5d)")
  set ylabel 'axial error'
  col = 6
  do for [p in panels] { @errorPanel; unset ylabel }
  unset multiplot
}

set terminal pngcairo size 1600,860 font "DejaVu Sans,10"
do for [c in "seed_transverse long_transverse"] {
  set output sprintf('%s/reference_%s.png', images, c)
  if (c eq "seed_transverse") { ra = 4; rb = 6; rc = 10; set xrange [0:18.5*d*1e3] } else { ra = 40; rb = 60; rc = 100; set xrange [0:200*d*1e3] }
  @regions
  set multiplot layout 2,4 title sprintf("%s, transverse end force: top (v - v_{ref}) / max_{window}|v_{ref}|, bottom (theta - theta_{ref}) / max_{window}|theta_{ref}|", \
      c eq "seed_transverse" ? "Seed layout (11 particles, elements of 2d)" : "Long chain (101 particles of 1001, elements of 5d)")
  do for [col = 7:8] {
    set ylabel (col == 7 ? 'transverse error' : 'rotation error')
    do for [p in panels] { @errorPanel; unset ylabel }
  }
  unset multiplot
}

# Fig. 5 of the seed, against the reference: Bridging Scale with the seed's continua (the square
# section unscaled and scaled by the volume fraction) and with the homogenized one.
set terminal pngcairo size 1200,460 font "DejaVu Sans,10"
set output sprintf('%s/reference_seed_profiles.png', images)
ra = 4; rb = 6; rc = 10
set xrange [0:12.5*d*1e3]
@regions
set key top left
set multiplot layout 1,2 title "Seed layout, Bridging Scale: displacements against the full-DE reference (line: reference particles; points: coupled particles; open: FE nodes)"
do for [col = 3:4] {
  c = col == 3 ? "seed_axial" : "seed_transverse"
  scale = col == 3 ? 1e12 : 1e9
  set title (col == 3 ? "axial compression, -1e-5 N" : "transverse shear, 9.0e-9 N")
  set ylabel (col == 3 ? 'u [pm]' : 'v [nm]')
  plot sprintf('%s/%s_reference_12.csv', dir, c) using ($1*1e3):(column(col - 1)*scale) with lines lw 2 lc rgb "black" title 'full DE', \
       for [p in "none_square vf_square hom_disc"] file(c, "bs", p) using ($1 == 0 ? $2*1e3 : 1/0):(column(col)*scale) \
         with points pt (p eq "hom_disc" ? 7 : p eq "vf_square" ? 5 : 9) ps 1.1 \
         lc rgb (p eq "hom_disc" ? "#1f5fbf" : p eq "vf_square" ? "#d62728" : "#ff9f1a") title panelTitle(p), \
       for [p in "none_square vf_square hom_disc"] file(c, "bs", p) using ($1 == 1 ? $2*1e3 : 1/0):(column(col)*scale) \
         with linespoints pt (p eq "hom_disc" ? 6 : p eq "vf_square" ? 4 : 8) ps 1.6 dt 4 \
         lc rgb (p eq "hom_disc" ? "#1f5fbf" : p eq "vf_square" ? "#d62728" : "#ff9f1a") notitle
}
unset multiplot
