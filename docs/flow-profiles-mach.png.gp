set terminal pngcairo size 1260,700 font ',10'
set output 'flow-profiles-mach.png'
set multiplot layout 2,3
set grid; set xrange [0:50]; set key top right
set title 'z = 34.3 mm'; set ylabel 'u_θ / U_{tip}'; set yrange [0:0.6]
set xlabel 'r (mm)'
plot 'flow-profiles-mach.png.dat' index 0 using ($1 == 34.3 ? $2 : 1/0):3 with lines lw 2 title '2 mm, Ma 0.17', 'flow-profiles-mach.png.dat' index 1 using ($1 == 34.3 ? $2 : 1/0):3 with lines lw 2 title '2 mm, Ma 0.087', 'flow-profiles-mach.png.dat' index 2 using ($1 == 34.3 ? $2 : 1/0):3 with lines lw 2 title '1 mm, Ma 0.17', 'flow-profiles-mach.png.dat' index 3 using ($1 == 34.3 ? $2 : 1/0):3 with lines lw 2 title '1 mm, Ma 0.087'
set title 'z = 75 mm'; set ylabel 'u_θ / U_{tip}'; set yrange [0:0.6]
set xlabel 'r (mm)'
plot 'flow-profiles-mach.png.dat' index 0 using ($1 == 75 ? $2 : 1/0):3 with lines lw 2 title '2 mm, Ma 0.17', 'flow-profiles-mach.png.dat' index 1 using ($1 == 75 ? $2 : 1/0):3 with lines lw 2 title '2 mm, Ma 0.087', 'flow-profiles-mach.png.dat' index 2 using ($1 == 75 ? $2 : 1/0):3 with lines lw 2 title '1 mm, Ma 0.17', 'flow-profiles-mach.png.dat' index 3 using ($1 == 75 ? $2 : 1/0):3 with lines lw 2 title '1 mm, Ma 0.087'
set title 'z = 100 mm'; set ylabel 'u_θ / U_{tip}'; set yrange [0:0.6]
set xlabel 'r (mm)'
plot 'flow-profiles-mach.png.dat' index 0 using ($1 == 100 ? $2 : 1/0):3 with lines lw 2 title '2 mm, Ma 0.17', 'flow-profiles-mach.png.dat' index 1 using ($1 == 100 ? $2 : 1/0):3 with lines lw 2 title '2 mm, Ma 0.087', 'flow-profiles-mach.png.dat' index 2 using ($1 == 100 ? $2 : 1/0):3 with lines lw 2 title '1 mm, Ma 0.17', 'flow-profiles-mach.png.dat' index 3 using ($1 == 100 ? $2 : 1/0):3 with lines lw 2 title '1 mm, Ma 0.087'
set title 'z = 34.3 mm'; set ylabel 'u_z / U_{tip}'; set yrange [-0.2:0.2]
set xlabel 'r (mm)'
plot 'flow-profiles-mach.png.dat' index 0 using ($1 == 34.3 ? $2 : 1/0):4 with lines lw 2 title '2 mm, Ma 0.17', 'flow-profiles-mach.png.dat' index 1 using ($1 == 34.3 ? $2 : 1/0):4 with lines lw 2 title '2 mm, Ma 0.087', 'flow-profiles-mach.png.dat' index 2 using ($1 == 34.3 ? $2 : 1/0):4 with lines lw 2 title '1 mm, Ma 0.17', 'flow-profiles-mach.png.dat' index 3 using ($1 == 34.3 ? $2 : 1/0):4 with lines lw 2 title '1 mm, Ma 0.087'
set title 'z = 75 mm'; set ylabel 'u_z / U_{tip}'; set yrange [-0.2:0.2]
set xlabel 'r (mm)'
plot 'flow-profiles-mach.png.dat' index 0 using ($1 == 75 ? $2 : 1/0):4 with lines lw 2 title '2 mm, Ma 0.17', 'flow-profiles-mach.png.dat' index 1 using ($1 == 75 ? $2 : 1/0):4 with lines lw 2 title '2 mm, Ma 0.087', 'flow-profiles-mach.png.dat' index 2 using ($1 == 75 ? $2 : 1/0):4 with lines lw 2 title '1 mm, Ma 0.17', 'flow-profiles-mach.png.dat' index 3 using ($1 == 75 ? $2 : 1/0):4 with lines lw 2 title '1 mm, Ma 0.087'
set title 'z = 100 mm'; set ylabel 'u_z / U_{tip}'; set yrange [-0.2:0.2]
set xlabel 'r (mm)'
plot 'flow-profiles-mach.png.dat' index 0 using ($1 == 100 ? $2 : 1/0):4 with lines lw 2 title '2 mm, Ma 0.17', 'flow-profiles-mach.png.dat' index 1 using ($1 == 100 ? $2 : 1/0):4 with lines lw 2 title '2 mm, Ma 0.087', 'flow-profiles-mach.png.dat' index 2 using ($1 == 100 ? $2 : 1/0):4 with lines lw 2 title '1 mm, Ma 0.17', 'flow-profiles-mach.png.dat' index 3 using ($1 == 100 ? $2 : 1/0):4 with lines lw 2 title '1 mm, Ma 0.087'
unset multiplot
