#pragma once
// The USP <711> Apparatus 2 (paddle) vessel and paddle, and the compaction die and punch, as
// triangle surfaces built from system/geometry.yaml. Axis z through the vessel centre; the
// inside bottom of the vessel at z = 0; SI units (m, m³).
#include "geometry/Stl.h"

#include <string>
#include <vector>

namespace tabletsim {

class Dict;

// Defaults are the nominal values of etc/geometry.yaml (the program reads that file; these
// serve tests and benchmarks).
struct UspDimensions {
    // vessel
    double vesselDiameter = 0.100; // inner diameter
    double vesselHeight = 0.185;   // inside bottom to rim
    double fillVolume = 9.0e-4;    // medium volume (m³)
    int segments = 256;            // facets around the circumference
    // paddle (blade in the x–z plane)
    double topChord = 0.0745;
    double bottomChord = 0.042;
    double bladeHeight = 0.019;
    double arcRadius = 0.0415; // lower corners, centred on the shaft axis
    double bladeThickness = 0.004;
    double shaftDiameter = 0.0095;
    double bladeClearance = 0.025; // blade bottom above the vessel inside bottom
    // compaction die
    double dieDiameter = 0.010;
    double dieHeight = 0.020;
    double punchClearance = 2.0e-5; // radial gap between punch and die wall

    double vesselRadius() const { return 0.5 * vesselDiameter; }
    double punchDiameter() const { return dieDiameter - 2.0 * punchClearance; }
    // Length of the blade's vertical sides between the top chord and the corner arcs (m);
    // negative when the dimensions cannot make a blade.
    double bladeSideLength() const;
};

// Reads system/geometry.yaml (its whole content; unknown keys are refused). Values that make
// no geometry (a blade wider than the vessel, a blade above the liquid, …) are InputErrors at
// their key; each value outside its USP <711> tolerance appends a warning naming the key.
UspDimensions readUspDimensions(const Dict& geometry, std::vector<std::string>& warnings);

// The liquid space: a cylinder of radius R = diameter/2 on a hemispherical bottom centred at
// z = R, closed by a flat cap at z = vesselHeight; normals point out of the liquid. The bowl's
// meridian in meridianSegments chords (0: enough for its volume within 1e-4, 79).
TriangleMesh vesselMesh(const UspDimensions& dims, int meridianSegments = 0);

// Blade and shaft as two overlapping closed shells (voxelise with the winding rule for their
// union), the blade in the x–z plane before rotation by angle_rad about the z axis.
TriangleMesh paddleMesh(const UspDimensions& dims, double angle_rad = 0.0);
// `mesh` turned by `angle` (rad) about the z axis, right-handed (the paddle's sense).
TriangleMesh rotatedAboutAxis(TriangleMesh mesh, double angle);

// Compaction tooling for LIGGGHTS (open surfaces): the die wall as a tube of dieDiameter and
// dieHeight from z = 0, normals towards the axis; the punch as a disc of punchDiameter at
// z = 0 with normal −z (move it to its start position in LIGGGHTS).
TriangleMesh dieMesh(const UspDimensions& dims);
TriangleMesh punchMesh(const UspDimensions& dims);

// Liquid volume in the ideal vessel filled to height h above the inside bottom (m³).
double liquidVolume(const UspDimensions& dims, double h);
// The liquid height for dims.fillVolume (m); InputError when the vessel cannot hold it.
double fillHeight(const UspDimensions& dims);

// Analytic volume of the ideal (not faceted) blade and shaft union, for checks (m³).
double bladeArea(const UspDimensions& dims);
double paddleVolume(const UspDimensions& dims);

} // namespace tabletsim
