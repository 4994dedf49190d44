#afcis-plot {"name":"signals","series":[{"csv":"variants/0-passive/traces.csv","label":"passive"},{"csv":"variants/1-AFC/traces.csv","label":"AFC"},{"csv":"variants/2-AFCIS-2/traces.csv","label":"AFCIS-2"},{"csv":"variants/3-AFCIS-3/traces.csv","label":"AFCIS-3"},{"csv":"variants/4-AFCIS-4/traces.csv","label":"AFCIS-4"}],"title":"paper_2008_compare","type":"signals"}
# Four paper signals (Zain et al. 2008, Fig. 6): redraw with `gnuplot 'signals.gp'`
set terminal pngcairo size 1400,900 font ',10' noenhanced
set output 'signals.png'
set datafile separator ','
set key top right
set grid
set multiplot layout 2,2 title 'paper_2008_compare'
set xlabel 'time (s)'
set ylabel 'body displacement (mm)'
plot './variants/0-passive/traces.csv' using 'time_s':(column('body_disp_m')*1000) with lines lw 1.5 title 'passive', \
     './variants/1-AFC/traces.csv' using 'time_s':(column('body_disp_m')*1000) with lines lw 1.5 title 'AFC', \
     './variants/2-AFCIS-2/traces.csv' using 'time_s':(column('body_disp_m')*1000) with lines lw 1.5 title 'AFCIS-2', \
     './variants/3-AFCIS-3/traces.csv' using 'time_s':(column('body_disp_m')*1000) with lines lw 1.5 title 'AFCIS-3', \
     './variants/4-AFCIS-4/traces.csv' using 'time_s':(column('body_disp_m')*1000) with lines lw 1.5 title 'AFCIS-4'
set xlabel 'time (s)'
set ylabel 'body acceleration (m/s^2)'
plot './variants/0-passive/traces.csv' using 'time_s':(column('body_acc_mps2')*1) with lines lw 1.5 title 'passive', \
     './variants/1-AFC/traces.csv' using 'time_s':(column('body_acc_mps2')*1) with lines lw 1.5 title 'AFC', \
     './variants/2-AFCIS-2/traces.csv' using 'time_s':(column('body_acc_mps2')*1) with lines lw 1.5 title 'AFCIS-2', \
     './variants/3-AFCIS-3/traces.csv' using 'time_s':(column('body_acc_mps2')*1) with lines lw 1.5 title 'AFCIS-3', \
     './variants/4-AFCIS-4/traces.csv' using 'time_s':(column('body_acc_mps2')*1) with lines lw 1.5 title 'AFCIS-4'
set xlabel 'time (s)'
set ylabel 'suspension deflection (mm)'
plot './variants/0-passive/traces.csv' using 'time_s':(column('susp_defl_m')*1000) with lines lw 1.5 title 'passive', \
     './variants/1-AFC/traces.csv' using 'time_s':(column('susp_defl_m')*1000) with lines lw 1.5 title 'AFC', \
     './variants/2-AFCIS-2/traces.csv' using 'time_s':(column('susp_defl_m')*1000) with lines lw 1.5 title 'AFCIS-2', \
     './variants/3-AFCIS-3/traces.csv' using 'time_s':(column('susp_defl_m')*1000) with lines lw 1.5 title 'AFCIS-3', \
     './variants/4-AFCIS-4/traces.csv' using 'time_s':(column('susp_defl_m')*1000) with lines lw 1.5 title 'AFCIS-4'
set xlabel 'time (s)'
set ylabel 'tyre deflection (mm)'
plot './variants/0-passive/traces.csv' using 'time_s':(column('tyre_defl_m')*1000) with lines lw 1.5 title 'passive', \
     './variants/1-AFC/traces.csv' using 'time_s':(column('tyre_defl_m')*1000) with lines lw 1.5 title 'AFC', \
     './variants/2-AFCIS-2/traces.csv' using 'time_s':(column('tyre_defl_m')*1000) with lines lw 1.5 title 'AFCIS-2', \
     './variants/3-AFCIS-3/traces.csv' using 'time_s':(column('tyre_defl_m')*1000) with lines lw 1.5 title 'AFCIS-3', \
     './variants/4-AFCIS-4/traces.csv' using 'time_s':(column('tyre_defl_m')*1000) with lines lw 1.5 title 'AFCIS-4'
unset multiplot
