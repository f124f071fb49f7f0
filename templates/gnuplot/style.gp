# The report's one plot style: eight colours; solid = forward (+) branch or data, dashed = the
# backward (-) branch (as Fig. 3.6), grey thin = reference lines (limits, undeformed ring).
set encoding utf8
# negative tick labels with the minus sign (U+2212), not a hyphen
set minussign
set border lw 1 lc rgb '#404040'
set grid lt 1 lw 0.5 lc rgb '#d0d0d0' dt 1
# The key below the plot, where it covers no curve and leaves the plot its full width (a figure
# may place it inside where the lint finds room: reports/lint.h).
set key below center horizontal Left reverse nobox samplen 3 font ',10'
# Axes end at the data (no run to the next tic), with 5 % headroom above and below the curves.
set autoscale xfix
set autoscale yfix
set offsets 0, 0, graph 0.05, graph 0.05
set tics font ',10'
set style line 1 lc rgb '#1f4e9c' lw 2 dt 1
set style line 2 lc rgb '#c0392b' lw 2 dt 1 pt 7 ps 1.2
set style line 3 lc rgb '#1e8449' lw 2 dt 1
set style line 4 lc rgb '#8e44ad' lw 2 dt 1
set style line 5 lc rgb '#d68910' lw 2 dt 1
set style line 6 lc rgb '#117a8b' lw 2 dt 1
set style line 7 lc rgb '#6e2c00' lw 2 dt 1
set style line 8 lc rgb '#7f8c8d' lw 1 dt 1
set style line 11 lc rgb '#1f4e9c' lw 2 dt 2
set style line 12 lc rgb '#c0392b' lw 2 dt 2
set style line 13 lc rgb '#1e8449' lw 2 dt 2
set style line 14 lc rgb '#8e44ad' lw 2 dt 2
set style line 15 lc rgb '#d68910' lw 2 dt 2
set style line 16 lc rgb '#117a8b' lw 2 dt 2
set style line 17 lc rgb '#6e2c00' lw 2 dt 2
set style line 18 lc rgb '#7f8c8d' lw 1 dt 2
set datafile separator ','
set datafile missing ''
