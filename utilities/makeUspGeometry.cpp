// makeUspGeometry: the USP <711> Apparatus 2 vessel and paddle, and the compaction die and
// punch, as STL surfaces in constant/geometry/ from system/geometry.yaml.
#include "core/Application.h"
#include "core/Log.h"
#include "geometry/UspGeometry.h"

#include <filesystem>
#include <iomanip>
#include <sstream>

using namespace tabletsim;

namespace {

std::string mm(double metres) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(2) << metres * 1e3 << " mm";
    return s.str();
}

} // namespace

int main(int argc, char** argv) {
    const ApplicationSpec spec{
        .name = "makeUspGeometry",
        .description =
            "Writes constant/geometry/{vessel,paddle,die,punch}.stl from the USP <711> Apparatus 2 dimensions in\n"
            "system/geometry.yaml (defaults: $TABLETSIM_DIR/etc/geometry.yaml), checking each against its tolerance.",
        .options = {
            {"ascii", "", "write every STL as ASCII (default: binary vessel and paddle, ASCII die and punch)"}}};
    return runApplication(argc, argv, spec, [](Application& app) {
        const Case& c = app.runCase();
        const Dict geometry = c.dictionary("geometry");
        std::vector<std::string> warnings;
        const UspDimensions dims = readUspDimensions(geometry, warnings);
        geometry.checkUnknown();
        for (const auto& w : warnings) Log::warning(w + " (set it in system/geometry.yaml)");

        const double h = fillHeight(dims);
        auto& o = Log::out();
        o << "Vessel: inner diameter " << mm(dims.vesselDiameter) << ", height " << mm(dims.vesselHeight) << ", fill "
          << dims.fillVolume * 1e6 << " mL to " << mm(h) << " above the inside bottom\n"
          << "Paddle: blade " << mm(dims.topChord) << " / " << mm(dims.bottomChord) << " wide, " << mm(dims.bladeHeight)
          << " high (vertical sides " << mm(dims.bladeSideLength()) << "), bottom " << mm(dims.bladeClearance)
          << " above the vessel bottom; shaft " << mm(dims.shaftDiameter) << "\n"
          << "Die: diameter " << mm(dims.dieDiameter) << ", height " << mm(dims.dieHeight) << "; punch diameter "
          << mm(dims.punchDiameter()) << "\n\n";

        struct Output {
            std::string file;
            TriangleMesh mesh;
            bool closed;
            StlFormat format;
        };
        const StlFormat big = app.has("ascii") ? StlFormat::ascii : StlFormat::binary;
        // LIGGGHTS reads ASCII STL: the compaction tooling stays ASCII.
        std::vector<Output> outputs{{"vessel.stl", vesselMesh(dims), true, big},
                                    {"paddle.stl", paddleMesh(dims), true, big},
                                    {"die.stl", dieMesh(dims), false, StlFormat::ascii},
                                    {"punch.stl", punchMesh(dims), false, StlFormat::ascii}};
        const std::filesystem::path dir = c.constant("geometry");
        for (auto& out : outputs) {
            out.mesh.name = out.file.substr(0, out.file.size() - 4);
            if (out.closed) {
                const SurfaceCheck check = checkClosed(out.mesh, out.file);
                for (const auto& w : check.warnings) Log::warning(w);
            }
            const Bounds b = out.mesh.bounds();
            o << std::left << std::setw(12) << out.file << std::right << std::setw(8) << out.mesh.triangles.size()
              << " triangles, bounds (" << b.min.x << " " << b.min.y << " " << b.min.z << ") (" << b.max.x << " "
              << b.max.y << " " << b.max.z << ") m" << (out.closed ? ", closed" : "") << '\n';
        }
        // The paddle's shells overlap: its volume is the analytic union, not the shells' sum.
        o << "\nVessel volume " << closedVolume(outputs[0].mesh) * 1e6 << " mL (faceted), paddle "
          << paddleVolume(dims) * 1e6 << " mL\n";
        if (app.dryRun()) {
            o << "\n-dry-run: nothing written\n";
            return;
        }
        std::filesystem::create_directories(dir);
        for (const auto& out : outputs) writeStl(dir / out.file, out.mesh, out.format);
        o << "\nWritten to " << dir.string() << '\n';
    });
}
