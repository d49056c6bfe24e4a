# Defaults of `calibrate --config configs/calibration_default.yaml` (FitOptions fields;
# command-line flags override). See docs/calibration.md.
fit:
  names: [static]            # Table 3.2 static: A_p, k_p, x_0 (shared), C_d,sup, C_d,exh
  starts: 4                  # base values + 3 seeded random points
  seed: 0
  start_spread: 0.4          # random points: log-factor uniform in ±0.4 (x0.67..x1.49)
  screen: 0                  # >0: pick the random starts as the lowest-cost of N points
  use_pressure: false        # add pressure residuals (needs pressure_pa)
  pressure_weight: null      # m/Pa; null = stroke / (P_sup - P_atm)
  max_nfev: 40               # residual evaluations per pass and start
  coarse_diff_step: 0.05     # absolute FD step on the log-factors, first pass
  diff_step: 0.01            # second pass and standard errors
  tolerance: 1.0e-5          # ftol = xtol of least_squares
  factor_range: [0.2, 5.0]   # allowed factor on every base value
