# Defaults for system/geometry.yaml: USP <711> Apparatus 2 (paddle), 1 L vessel, and a
# cylindrical die for compaction. SI units (m, m³). makeUspGeometry writes the STL files.
format: 1
vessel:
  diameter: 0.100        # inner diameter; USP 0.098–0.106
  height: 0.185          # USP 0.160–0.210
  fillVolume: 9.0e-4     # 900 mL of medium
  segments: 256          # facets around the circumference
paddle:
  topChord: 0.0745       # USP 0.0740–0.0750
  bottomChord: 0.042     # USP 0.042
  bladeHeight: 0.019     # USP 0.019 ± 0.0005
  arcRadius: 0.0415      # USP 0.0415
  bladeThickness: 0.004  # USP 0.003–0.005
  shaftDiameter: 0.0095  # USP 0.0094–0.0101
  bladeClearance: 0.025  # blade bottom above the vessel inside bottom; USP 0.025 ± 0.002
die:
  diameter: 0.010        # a 10 mm tablet
  height: 0.020
  punchClearance: 2.0e-5 # radial gap between punch and die wall
