set datafile separator ','
set fit quiet errorvariables prescale
FIT_LIMIT = 1e-15
FIT_MAXITER = 10000
f1(x) = 100*(1 - exp(-k1*x)); k1 = 0.05
fit f1(x) 'firstOrder.csv' using 1:2 via k1
print sprintf("first-order k1 %.12g %.12g", k1, k1_err)
w(x) = x > L ? 100*(1 - exp(-((x - L)/tau)**b)) : 0; tau = 20; b = 1; L = 1
fit w(x) 'weibull.csv' using 1:2 via tau, b, L
print sprintf("weibull tau %.12g %.12g beta %.12g %.12g Tlag %.12g %.12g", tau, tau_err, b, b_err, L, L_err)
kp(x) = k*x**n; k = 5; n = 0.5
fit kp(x) 'korsmeyerPeppas.csv' using 1:($2 <= 60 ? $2 : NaN) via k, n
print sprintf("korsmeyer-peppas kKP %.12g %.12g n %.12g %.12g", k, k_err, n, n_err)
