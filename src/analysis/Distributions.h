#pragma once
// The few distribution functions the statistics need, in double precision.
namespace tabletsim::analysis {

double normalCdf(double z);
double normalQuantile(double p);            // inverse of normalCdf, 0 < p < 1
double regularizedBeta(double x, double a, double b); // I_x(a, b)
double fQuantile(double p, double d1, double d2);     // inverse CDF of Fisher's F(d1, d2)

} // namespace tabletsim::analysis
