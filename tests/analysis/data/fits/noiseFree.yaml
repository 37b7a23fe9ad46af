# Noise-free curves generated from these parameters at these times (minutes); the fit must
# recover the parameters to 1e-6 relative.
tolerance: 1.0e-6
times: [2, 5, 10, 15, 20, 30, 45, 60, 90, 120]
curves:
  - {model: zero-order, parameters: [0.7]}
  - {model: first-order, parameters: [0.045]}
  - {model: higuchi, parameters: [9.5]}
  - {model: korsmeyer-peppas, parameters: [6.5, 0.55]}
  - {model: hixson-crowell, parameters: [0.0061]}
  - {model: weibull, parameters: [28.0, 1.3, 1.5]}
