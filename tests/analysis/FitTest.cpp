#include "TestData.h"
#include "analysis/Fit.h"
#include "analysis/Profile.h"
#include "core/Error.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace tabletsim;
using namespace tabletsim::analysis;
using namespace tabletsim::analysis::test;

// data/fits/noiseFree.yaml: every model recovers the parameters of its own curve.
TEST(Fit, RecoversNoiseFreeParameters) {
    const YAML::Node spec = yamlFile("fits/noiseFree.yaml");
    const auto times = spec["times"].as<std::vector<double>>();
    const double tol = spec["tolerance"].as<double>();
    for (const auto& c : spec["curves"]) {
        const ReleaseModel& m = releaseModel(c["model"].as<std::string>());
        SCOPED_TRACE(m.name());
        const auto truth = c["parameters"].as<std::vector<double>>();
        std::vector<double> F;
        for (double t : times) F.push_back(m.released(t, truth));
        const FitResult f = fitModel(m, times, F);
        EXPECT_TRUE(f.converged);
        for (std::size_t i = 0; i < truth.size(); ++i) EXPECT_NEAR(f.values[i], truth[i], tol * std::abs(truth[i])) << f.names[i];
        EXPECT_NEAR(f.adjustedRSquared, 1.0, 1e-9);
    }
}

// data/fits/noisy.yaml: the same minimum as gnuplot's fit, and a sum of squares no larger than
// gnuplot's at its own parameters (gnuplot stops where its one-sided difference derivatives do).
TEST(Fit, AgreesWithGnuplotOnNoisyData) {
    const YAML::Node spec = yamlFile("fits/noisy.yaml");
    for (const auto& c : spec["fits"]) {
        SCOPED_TRACE(c["model"].as<std::string>());
        const ReleaseModel& m = releaseModel(c["model"].as<std::string>());
        const Profile p = readProfile(data("fits/" + c["file"].as<std::string>()));
        const FitResult f = fitModel(m, p.time_min, p.meanProfile());
        const auto values = c["values"].as<std::vector<double>>(), errors = c["errors"].as<std::vector<double>>();
        const double tol = c["tolerance"] ? c["tolerance"].as<double>() : spec["tolerance"].as<double>();
        const double seTol = spec["errorTolerance"].as<double>();
        double gnuplotSse = 0.0;
        for (std::size_t i = 0; i < f.time_min.size(); ++i) {
            const double r = f.released[i] - m.released(f.time_min[i], values);
            gnuplotSse += r * r;
        }
        EXPECT_LE(f.sse, gnuplotSse * (1.0 + 1e-12));
        for (std::size_t i = 0; i < values.size(); ++i) {
            EXPECT_NEAR(f.values[i], values[i], tol * std::abs(values[i])) << f.names[i];
            EXPECT_NEAR(f.standardErrors[i], errors[i], seTol * std::abs(errors[i])) << "SE " << f.names[i];
        }
    }
}

// Adjusted R^2 and AIC by their definitions on a one-parameter fit.
TEST(Fit, Statistics) {
    const std::vector<double> t{10, 20, 30}, F{21, 39, 61};
    const FitResult f = fitModel(releaseModel("zero-order"), t, F);
    const double k = (10 * 21 + 20 * 39 + 30 * 61) / (100.0 + 400 + 900); // least squares through 0
    EXPECT_NEAR(f.values[0], k, 1e-12);
    double sse = 0;
    for (int i = 0; i < 3; ++i) sse += (F[i] - k * t[i]) * (F[i] - k * t[i]);
    const double mean = (21 + 39 + 61) / 3.0;
    double sst = 0;
    for (double v : F) sst += (v - mean) * (v - mean);
    EXPECT_NEAR(f.adjustedRSquared, 1 - (sse / sst) * 2.0 / 2.0, 1e-12);
    EXPECT_NEAR(f.aic, 3 * std::log(sse) + 2, 1e-9);
    EXPECT_THROW(fitModel(releaseModel("weibull"), {10, 20}, {30, 50}), InputError);
    EXPECT_THROW(releaseModel("gompertz"), InputError);
}
