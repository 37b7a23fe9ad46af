format: 1
rpm: 100
resolution:
  dx: 4.0e-3
latticeTipVelocity: 0.1
collision:
  type: trt
les:
  type: smagorinsky
  smagorinskyConstant: 0.14
precision: float
