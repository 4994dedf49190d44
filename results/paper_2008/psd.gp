#afcis-plot {"band_high":3.0,"band_low":0.5,"csv":"psd.csv","labels":["passive","AFC","AFCIS-2","AFCIS-3","AFCIS-4"],"max_hz":9.0,"mode_hz":1.220703125,"name":"psd","title":"paper_2008_compare: Welch PSD of susp_defl_m","type":"psd","ylabel":"PSD of susp_defl_m (m^2/Hz)"}
# Welch PSD around the first mode: redraw with `gnuplot 'psd.gp'`
set terminal pngcairo size 1100,700 font ',10' noenhanced
set output 'psd.png'
set datafile separator ','
set grid
set key top right
set title 'paper_2008_compare: Welch PSD of susp_defl_m'
set xlabel 'frequency (Hz)'
set ylabel 'PSD of susp_defl_m (m^2/Hz)'
set logscale y
set format y '%.0e'
set xrange [0:9]
set obj 1 rect from 0.5, graph 0 to 3, graph 1 fc rgb '#eeeeee' behind
set arrow 1 from 1.2207, graph 0 to 1.2207, graph 1 nohead dt 2 lc rgb 'black'
set label 1 'first mode 1.22 Hz' at 1.2207, graph 0.95 offset 1,0
plot './psd.csv' using 1:2 with lines lw 1.5 title 'passive', \
     './psd.csv' using 1:3 with lines lw 1.5 title 'AFC', \
     './psd.csv' using 1:4 with lines lw 1.5 title 'AFCIS-2', \
     './psd.csv' using 1:5 with lines lw 1.5 title 'AFCIS-3', \
     './psd.csv' using 1:6 with lines lw 1.5 title 'AFCIS-4'
