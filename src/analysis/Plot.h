#pragma once
// Release plots drawn by gnuplot (Debian gnuplot-nox): we write a script with the data inline and
// run it, keeping the script beside the PNG (FILE.png.gp) so a plot can be restyled and redrawn.
#include "Fit.h"
#include "Profile.h"

#include <filesystem>
#include <string>
#include <vector>

namespace tabletsim::analysis {

struct PlotCurve {
    const Profile* profile;
    std::string title;  // legend text, e.g. "test.csv (f2 = 64.6)"
};

// Several profiles: mean with the unit range (min-max) as error bars.
void plotProfiles(const std::vector<PlotCurve>& curves, const std::string& title, const std::filesystem::path& png);
// One profile: every unit as a thin line, the mean on top.
void plotUnits(const Profile& profile, const std::filesystem::path& png);
// Fitted models over the mean data of a profile.
void plotFits(const Profile& profile, const std::vector<FitResult>& fits, const std::filesystem::path& png);

// Runs gnuplot on `script`; throws Error with gnuplot's exit status when it fails or is missing.
void runGnuplot(const std::filesystem::path& script, const std::filesystem::path& png);

} // namespace tabletsim::analysis
