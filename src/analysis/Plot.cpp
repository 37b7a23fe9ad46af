#include "Plot.h"

#include "Report.h"
#include "core/Error.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace tabletsim::analysis {

namespace fs = std::filesystem;

namespace {

// gnuplot single-quoted strings: a quote is doubled.
std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
    return q + "'";
}

std::string header(const fs::path& png, const std::string& title) {
    std::ostringstream s;
    s << "set terminal pngcairo size 1000,700 enhanced font 'sans,12'\n"
      << "set output " << quoted(png.string()) << "\n"
      << "set title " << quoted(title) << " noenhanced\n"
      << "set xlabel 'time [min]'\nset ylabel 'released [% of label claim]'\n"
      << "set key bottom right noenhanced\nset grid\nset yrange [0:*]\nset xrange [0:*]\n";
    return s.str();
}

fs::path scriptFor(const fs::path& png) { return fs::path(png.string() + ".gp"); }

void write(const fs::path& file, const std::string& text) {
    if (file.has_parent_path()) fs::create_directories(file.parent_path());
    std::ofstream out(file);
    if (!out) throw Error("cannot write " + file.string());
    out << text;
}

} // namespace

void runGnuplot(const fs::path& script, const fs::path& png) {
    std::error_code ec;
    fs::remove(png, ec);
    const std::string cmd = "gnuplot " + quoted(script.string()) + " 2>&1";
    const int rc = std::system(cmd.c_str());
    if (rc != 0 || !fs::exists(png))
        throw Error("gnuplot failed on " + script.string() + " (status " + std::to_string(rc) +
                    "); it comes with Debian's gnuplot-nox: apt-get install --no-install-recommends gnuplot-nox");
}

void plotProfiles(const std::vector<PlotCurve>& curves, const std::string& title, const fs::path& png) {
    std::ostringstream s;
    s << header(png, title);
    for (std::size_t c = 0; c < curves.size(); ++c) {
        const Profile& p = *curves[c].profile;
        s << "$profile" << c << " << EOD\n";
        for (std::size_t i = 0; i < p.times(); ++i) {
            const auto u = p.unitValues(i);
            s << exactText(p.time_min[i]) << ' ' << exactText(p.mean(i)) << ' ' << exactText(*std::min_element(u.begin(), u.end()))
              << ' ' << exactText(*std::max_element(u.begin(), u.end())) << '\n';
        }
        s << "EOD\n";
    }
    s << "plot ";
    for (std::size_t c = 0; c < curves.size(); ++c)
        s << (c ? ", \\\n     " : "") << "$profile" << c << " using 1:2:3:4 with yerrorlines lw 2 pt 7 title "
          << quoted(curves[c].title);
    s << '\n';
    write(scriptFor(png), s.str());
    runGnuplot(scriptFor(png), png);
}

void plotUnits(const Profile& p, const fs::path& png) {
    std::ostringstream s;
    s << header(png, p.name + ": " + std::to_string(p.units()) + " units and mean");
    s << "$units << EOD\n";
    for (std::size_t i = 0; i < p.times(); ++i) {
        s << exactText(p.time_min[i]) << ' ' << exactText(p.mean(i));
        for (double v : p.unitValues(i)) s << ' ' << exactText(v);
        s << '\n';
    }
    s << "EOD\nplot for [u=3:" << p.units() + 2 << "] $units using 1:u with lines lw 1 lc rgb '#a0a0c0' notitle, \\\n"
      << "     $units using 1:2 with linespoints lw 3 pt 7 lc rgb '#c00000' title 'mean'\n";
    write(scriptFor(png), s.str());
    runGnuplot(scriptFor(png), png);
}

void plotFits(const Profile& p, const std::vector<FitResult>& fits, const fs::path& png) {
    std::ostringstream s;
    s << header(png, p.name + ": model fits to the mean");
    s << "$data << EOD\n";
    for (std::size_t i = 0; i < p.times(); ++i) s << exactText(p.time_min[i]) << ' ' << exactText(p.mean(i)) << '\n';
    s << "EOD\n";
    // Each fitted curve sampled finely: gnuplot draws what we computed, no formula is retyped.
    const double tEnd = p.time_min.back();
    for (std::size_t f = 0; f < fits.size(); ++f) {
        const ReleaseModel& m = releaseModel(fits[f].model);
        s << "$fit" << f << " << EOD\n";
        for (int k = 0; k <= 400; ++k) {
            const double t = tEnd * k / 400.0;
            double F = m.released(t, fits[f].values);
            if (t > 0.0 && F > m.fitsUpTo_pct() + 5.0) break; // Korsmeyer-Peppas: only where it holds
            s << exactText(t) << ' ' << exactText(F) << '\n';
        }
        s << "EOD\n";
    }
    s << "plot $data using 1:2 with points pt 7 ps 1.5 lc rgb 'black' title 'mean data'";
    for (std::size_t f = 0; f < fits.size(); ++f)
        s << ", \\\n     $fit" << f << " using 1:2 with lines lw 2 title "
          << quoted(fits[f].model + " (adj. R^2 = " + fixed(fits[f].adjustedRSquared, 4) + ")");
    s << '\n';
    write(scriptFor(png), s.str());
    runGnuplot(scriptFor(png), png);
}

} // namespace tabletsim::analysis
