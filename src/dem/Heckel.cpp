#include "Heckel.h"

#include "core/Error.h"

#include <cmath>

namespace tabletsim::dem {

HeckelFit fitHeckel(const std::vector<double>& pressure, const std::vector<double>& solidFraction) {
    std::vector<double> x, y;
    for (std::size_t i = 0; i < pressure.size() && i < solidFraction.size(); ++i)
        if (pressure[i] > 0 && solidFraction[i] > 0 && solidFraction[i] < 1) {
            x.push_back(pressure[i]);
            y.push_back(std::log(1.0 / (1.0 - solidFraction[i])));
        }
    if (x.size() < 6)
        throw Error("Heckel fit: " + std::to_string(x.size()) + " loading samples with P > 0; need at least 6");
    const std::size_t w = x.size() / 2;
    HeckelFit best;
    best.r2 = -1;
    for (std::size_t a = 0; a + w <= x.size(); ++a) {
        double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
        for (std::size_t i = a; i < a + w; ++i) {
            sx += x[i];
            sy += y[i];
            sxx += x[i] * x[i];
            sxy += x[i] * y[i];
            syy += y[i] * y[i];
        }
        const double n = static_cast<double>(w);
        const double vx = sxx - sx * sx / n, vy = syy - sy * sy / n, cxy = sxy - sx * sy / n;
        if (vx <= 0 || vy <= 0) continue;
        const double r2 = cxy * cxy / (vx * vy);
        if (r2 > best.r2) {
            best.slope = cxy / vx;
            best.intercept = (sy - best.slope * sx) / n;
            best.r2 = r2;
            best.pressureLow = x[a];
            best.pressureHigh = x[a + w - 1];
            best.points = w;
        }
    }
    if (best.r2 < 0 || best.slope <= 0) throw Error("Heckel fit: the loading branch does not densify with pressure");
    best.yieldPressure = 1.0 / best.slope;
    return best;
}

} // namespace tabletsim::dem
