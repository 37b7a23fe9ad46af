#include "ReleaseModels.h"

#include "core/Error.h"

#include <cmath>
#include <map>

namespace tabletsim::analysis {

namespace {

// Slope of y = k x through the origin.
double slopeThroughOrigin(const std::vector<double>& x, const std::vector<double>& y) {
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxy += x[i] * y[i];
        sxx += x[i] * x[i];
    }
    return sxx > 0.0 ? sxy / sxx : 1.0;
}

// Least-squares line y = a + b x: {a, b}.
std::pair<double, double> line(const std::vector<double>& x, const std::vector<double>& y) {
    const double n = double(x.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sx += x[i];
        sy += y[i];
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
    }
    const double d = n * sxx - sx * sx;
    if (x.size() < 2 || d == 0.0) return {0.0, 1.0};
    const double b = (n * sxy - sx * sy) / d;
    return {(sy - b * sx) / n, b};
}

class ZeroOrder : public ReleaseModel {
public:
    std::string name() const override { return "zero-order"; }
    std::string formula() const override { return "F = k0 t"; }
    std::vector<std::string> parameters() const override { return {"k0 [%/min]"}; }
    double released(double t, const std::vector<double>& p) const override { return p[0] * t; }
    std::vector<double> initialGuess(const std::vector<double>& t, const std::vector<double>& F) const override {
        return {slopeThroughOrigin(t, F)};
    }
};

class FirstOrder : public ReleaseModel {
public:
    std::string name() const override { return "first-order"; }
    std::string formula() const override { return "F = 100 (1 - exp(-k1 t))"; }
    std::vector<std::string> parameters() const override { return {"k1 [1/min]"}; }
    double released(double t, const std::vector<double>& p) const override { return 100.0 * -std::expm1(-p[0] * t); }
    std::vector<double> initialGuess(const std::vector<double>& t, const std::vector<double>& F) const override {
        std::vector<double> x, y;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (F[i] > 0.0 && F[i] < 99.0) {
                x.push_back(t[i]);
                y.push_back(-std::log1p(-F[i] / 100.0));
            }
        return {x.empty() ? 1.0 / t.back() : slopeThroughOrigin(x, y)};
    }
};

class Higuchi : public ReleaseModel {
public:
    std::string name() const override { return "higuchi"; }
    std::string formula() const override { return "F = kH t^0.5"; }
    std::vector<std::string> parameters() const override { return {"kH [%/min^0.5]"}; }
    double released(double t, const std::vector<double>& p) const override { return p[0] * std::sqrt(t); }
    std::vector<double> initialGuess(const std::vector<double>& t, const std::vector<double>& F) const override {
        std::vector<double> x;
        for (double v : t) x.push_back(std::sqrt(v));
        return {slopeThroughOrigin(x, F)};
    }
};

class KorsmeyerPeppas : public ReleaseModel {
public:
    std::string name() const override { return "korsmeyer-peppas"; }
    std::string formula() const override { return "F = kKP t^n  (points up to 60 %)"; }
    std::vector<std::string> parameters() const override { return {"kKP [%/min^n]", "n [-]"}; }
    double released(double t, const std::vector<double>& p) const override { return p[0] * std::pow(t, p[1]); }
    std::vector<double> initialGuess(const std::vector<double>& t, const std::vector<double>& F) const override {
        std::vector<double> x, y;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (F[i] > 0.0) {
                x.push_back(std::log(t[i]));
                y.push_back(std::log(F[i]));
            }
        const auto [a, b] = line(x, y);
        return {std::exp(a), b};
    }
    double fitsUpTo_pct() const override { return 60.0; }
};

class HixsonCrowell : public ReleaseModel {
public:
    std::string name() const override { return "hixson-crowell"; }
    std::string formula() const override { return "F = 100 (1 - (1 - kHC t)^3), 100 after t = 1/kHC"; }
    std::vector<std::string> parameters() const override { return {"kHC [1/min]"}; }
    double released(double t, const std::vector<double>& p) const override {
        const double r = 1.0 - p[0] * t; // cube root of the fraction left (Hixson & Crowell 1931)
        return r <= 0.0 ? 100.0 : 100.0 * (1.0 - r * r * r);
    }
    std::vector<double> initialGuess(const std::vector<double>& t, const std::vector<double>& F) const override {
        std::vector<double> y;
        for (double v : F) y.push_back(1.0 - std::cbrt(std::max(0.0, 1.0 - std::min(v, 99.9) / 100.0)));
        return {slopeThroughOrigin(t, y)};
    }
};

class Weibull : public ReleaseModel {
public:
    std::string name() const override { return "weibull"; }
    std::string formula() const override { return "F = 100 (1 - exp(-((t - Tlag)/tau)^beta)), 0 before Tlag"; }
    std::vector<std::string> parameters() const override { return {"tau [min]", "beta [-]", "Tlag [min]"}; }
    double released(double t, const std::vector<double>& p) const override {
        if (p[0] <= 0.0 || p[1] <= 0.0) return std::numeric_limits<double>::quiet_NaN();
        if (t <= p[2]) return 0.0;
        return 100.0 * -std::expm1(-std::pow((t - p[2]) / p[0], p[1]));
    }
    std::vector<double> initialGuess(const std::vector<double>& t, const std::vector<double>& F) const override {
        // ln(-ln(1 - F/100)) = beta ln t - beta ln tau, with no lag to start from.
        std::vector<double> x, y;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (F[i] > 0.5 && F[i] < 99.5) {
                x.push_back(std::log(t[i]));
                y.push_back(std::log(-std::log1p(-F[i] / 100.0)));
            }
        if (x.size() < 2) return {t.empty() ? 1.0 : t[t.size() / 2], 1.0, 0.0};
        const auto [a, b] = line(x, y);
        const double beta = b > 0.05 ? b : 1.0;
        return {std::exp(-a / beta), beta, 0.0};
    }
};

const std::map<std::string, std::unique_ptr<ReleaseModel>>& registry() {
    static const auto models = [] {
        std::map<std::string, std::unique_ptr<ReleaseModel>> m;
        auto add = [&](std::unique_ptr<ReleaseModel> model) { m[model->name()] = std::move(model); };
        add(std::make_unique<ZeroOrder>());
        add(std::make_unique<FirstOrder>());
        add(std::make_unique<Higuchi>());
        add(std::make_unique<KorsmeyerPeppas>());
        add(std::make_unique<HixsonCrowell>());
        add(std::make_unique<Weibull>());
        return m;
    }();
    return models;
}

} // namespace

std::vector<std::string> releaseModelNames() {
    // In the order of the literature: simplest first.
    return {"zero-order", "first-order", "higuchi", "korsmeyer-peppas", "hixson-crowell", "weibull"};
}

const ReleaseModel& releaseModel(const std::string& name) {
    auto it = registry().find(name);
    if (it == registry().end()) {
        std::string valid;
        for (const auto& n : releaseModelNames()) valid += (valid.empty() ? "" : ", ") + n;
        throw InputError("unknown release model '" + name + "'; valid: " + valid + " (or all)");
    }
    return *it->second;
}

} // namespace tabletsim::analysis
