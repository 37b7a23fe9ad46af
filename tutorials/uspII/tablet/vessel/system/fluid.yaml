# Water at 37 °C (the seed's 993.3 kg/m³, 6.97e-7 m²/s), 1 mm cells, the paddle at 50 rpm (the
# usual speed for immediate-release tablets), its tip at 0.1 in lattice units.
format: 1
rpm: 50
resolution:
  dx: 1.0e-3
latticeTipVelocity: 0.1
collision:
  type: trt
les:
  type: smagorinsky
  smagorinskyConstant: 0.14
precision: float
