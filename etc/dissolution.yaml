# Defaults for system/dissolution.yaml: Noyes–Whitney dissolution, water uptake, swelling.
# Sodium carbonate after the seed dissertation (Tables 2.1, 4.1); see DESIGN.md §7.
format: 1
solubility: 307.0             # kg/m³ of solution (seed: 30.7 g/100 g water at 25 °C)
diffusivity: 1.12e-9          # m²/s (25 °C value; ~1.5e-9 at 37 °C)
massTransfer:
  type: constant              # constant | sherwood
  coefficient: 1.0e-5         # m/s, K₀ of the seed
waterUptake:
  type: none                  # none | exposedArea
  rate: 1.0e-6                # m/s of water front, exposedArea only (chosen, not measured)
  maxSwellingRatio: 1.5       # final/initial radius of a disintegrant particle
bondWeakening:
  wetAdhesionFraction: 0.1    # fraction of the dry adhesion left once wetted
