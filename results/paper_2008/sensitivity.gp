#afcis-plot {"name":"sensitivity","type":"sensitivity","types":["zv","zvd","zvdd","ei"]}
# Shaper sensitivity: redraw with `gnuplot sensitivity.gp`
set terminal pngcairo size 1400,600 font ',10' noenhanced
set output 'sensitivity.png'
set datafile separator ','
set grid
set multiplot layout 1,2
set title 'Residual vibration of the impulse sequence (docs/model.md section 3)'
set xlabel 'mode frequency / design frequency'
set ylabel 'V (-)'
set arrow 1 from graph 0, first 0.05 to graph 1, first 0.05 nohead dt 2
plot './sensitivity.csv' using 1:2 with lines lw 2 title 'zv', './sensitivity.csv' using 1:3 with lines lw 2 title 'zvd', './sensitivity.csv' using 1:4 with lines lw 2 title 'zvdd', './sensitivity.csv' using 1:5 with lines lw 2 title 'ei'
unset arrow 1
set title 'Closed loop, nonlinear plant: RMS body acceleration'
set xlabel 'shaper frequency error (%)'
set ylabel 'RMS body acceleration (m/s^2)'
plot './closed_loop.csv' using ($1*100):2 with linespoints lw 2 title 'zv', './closed_loop.csv' using ($1*100):3 with linespoints lw 2 title 'zvd', './closed_loop.csv' using ($1*100):4 with linespoints lw 2 title 'zvdd', './closed_loop.csv' using ($1*100):5 with linespoints lw 2 title 'ei'
unset multiplot
