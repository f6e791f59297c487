# Sect. 6.2: robust sampled-data H∞ control by the input-delay approach (Theorem 6.8).
name: ch6_2_sampled_data
title: Robust sampled-data H∞ control (input-delay approach)
book_section: "6.2"
description: >
  The Table 6.1 quarter car with zmax = 0.08 m, umax = 1500 N and ρ = 1, controlled by
  u(t) = K x(t_k) through a zero-order hold of period h. Theorem 6.8 (6.68)–(6.70) is
  solved as printed (the bound −P̄Q̄⁻¹P̄ ⪯ Q̄ − 2P̄, i.e. ε = 1) at h = 10 ms (sd), swept
  over the five periods of Table 6.2 (the sweep's points h = 0.005 … 0.025 s, each its
  own design, certificate and runs) and, at h = 10 ms, on the four-vertex polytope
  ms = 973 ± 100 kg, mu = 114 ± 10 kg (the variants are its vertices). Each design's artifact carries the
  true sampled loop: the spectral radius of Φ(h) + Γ(h)K on the nominal plant and the
  vertices, and a lifted L2-gain lower bound, which stays below γ. Our γ lie 0.06–0.35 %
  below the book's, as expected of the LMI toolbox's mincx, which stops within a relative
  1e-2. The γ-optimal gain is not unique: gain entries are compared for information.
  The book's robust gain certifies the same γ as our robust optimum. Its nominal gain,
  as printed, certifies only γ ≈ 225 at h = 10 ms; with the sign of its last entry
  flipped (the printed −0.5438 is the robust gain's last entry with a minus sign) it
  certifies γ ≈ 9.0, so the printed sign is likely a misprint. Searching ε (sd_h25_eps,
  sd_robust_eps) shows that much of Table 6.2's growth of γ with h comes from fixing
  ε = 1. The continuous gain K_c, run without a sampler, exceeds the force limit on the
  bump; its saturated run shows what the limit does. The LMIs guarantee the constraints
  for ‖w‖₂² ≤ ρ/γ² (0.013 m²/s at γ = 8.6); the bump carries 0.044 m²/s, so its
  constraint ratios test beyond the guarantee, and the design at h = 25 ms
  (ρ/γ² = 0.002 m²/s) does exceed the force limit on it (sd_h25_saturated clips it).
vehicle:
  model: quarter_car
  preset: table_6_1
limits:
  stroke_max: 0.08
  force_max: 1500
controllers:
  passive: {type: passive, label: Passive}
  sd:
    type: sampled_data_hinf
    label: "Sampled-data H∞, ε = 1"
    rho: 1.0
    actuator: [{type: sampled, period: 0.01}]
  sd_h25_saturated:
    type: sampled_data_hinf
    label: Sampled-data H∞, h = 25 ms, saturated at umax
    rho: 1.0
    actuator: [{type: sampled, period: 0.025}, {type: saturated}]
  sd_h25_eps:
    type: sampled_data_hinf
    label: Sampled-data H∞, h = 25 ms, ε searched
    rho: 1.0
    epsilon: [2, 3, 4]
    actuator: [{type: sampled, period: 0.025}]
  sd_robust:
    type: sampled_data_hinf
    label: Robust sampled-data H∞, h = 10 ms
    rho: 1.0
    polytope: {ms: [873, 1073], mu: [104, 124]}
    actuator: [{type: sampled, period: 0.01}]
  sd_robust_eps:
    type: sampled_data_hinf
    label: Robust sampled-data H∞, h = 10 ms, ε searched
    rho: 1.0
    polytope: {ms: [873, 1073], mu: [104, 124]}
    epsilon: [2, 3, 4]
    actuator: [{type: sampled, period: 0.01}]
  book_nominal:
    type: sampled_data_hinf
    label: Book's nominal K (h = 10 ms), certified
    rho: 1.0
    fixed_gain: [764.6, 3636.2, -5329.2, -543.8]
    actuator: [{type: sampled, period: 0.01}]
  book_nominal_flipped:
    type: sampled_data_hinf
    label: Book's nominal K, last entry +543.8, certified
    rho: 1.0
    fixed_gain: [764.6, 3636.2, -5329.2, 543.8]
    actuator: [{type: sampled, period: 0.01}]
  book_robust:
    type: sampled_data_hinf
    label: Book's robust K (h = 10 ms), certified on the polytope
    rho: 1.0
    polytope: {ms: [873, 1073], mu: [104, 124]}
    fixed_gain: [1330.8, 3956.4, -5581.9, 543.8]
    actuator: [{type: sampled, period: 0.01}]
  k_continuous:
    type: given_gain
    label: Continuous K_c (no sampler)
    gain: [-89220, -1447, -36650, 1491]
  k_continuous_saturated:
    type: given_gain
    label: Continuous K_c, saturated at umax
    gain: [-89220, -1447, -36650, 1491]
    actuator: [{type: saturated}]
sweep:
  controllers: [sd]
  parameters:
    - key: controllers.sd.actuator.0.period
      name: h
      label: sampling period h
      unit: s
      values: [0.005, 0.01, 0.015, 0.02, 0.025]
report:
  figure_controllers: [passive, sd, sd_robust, book_robust, k_continuous]
  plots:
    - name: gamma_vs_period
      title: "γmin versus the sampling period h (Table 6.2)"
      caption: >
        The smallest γ Theorem 6.8 guarantees (‖z̈s‖2 < γ‖żr‖2) on the nominal plant for
        each h, with ε = 1 as printed, and at h = 25 ms with ε searched.
      x_label: "sampling period h (s)"
      y_label: "γmin (1/s)"
      published: true
      series:
        - label: "Theorem 6.8, ε = 1"
          x: sweep.points.*.values.h
          y: sweep.points.*.controllers.sd.gamma
        - label: "Theorem 6.8, ε searched"
          controllers: [sd_h25_eps]
          x: controllers.{c}.design.period
          y: controllers.{c}.gamma
variants:
  ms873_mu104: {ms: 873.0, mu: 104.0}
  ms873_mu124: {ms: 873.0, mu: 124.0}
  ms1073_mu104: {ms: 1073.0, mu: 104.0}
  ms1073_mu124: {ms: 1073.0, mu: 124.0}
inputs:
  bump: {type: bump, amplitude: 0.06, length: 5.0, speed: 12.5, duration: 2.5}
simulation:
  dt: 0.001
published:
  - quantity: sweep.points.h=0p005.controllers.sd.gamma
    value: 8.3651
    source: "Table 6.2, h = 5 ms"
    rtol: 0.01
  - quantity: sweep.points.h=0p01.controllers.sd.gamma
    value: 8.6758
    source: "Sect. 6.2.3 and Table 6.2, h = 10 ms"
    rtol: 0.01
  - quantity: sweep.points.h=0p015.controllers.sd.gamma
    value: 9.7879
    source: "Table 6.2, h = 15 ms"
    rtol: 0.01
  - quantity: sweep.points.h=0p02.controllers.sd.gamma
    value: 12.4934
    source: "Table 6.2, h = 20 ms"
    rtol: 0.01
  - quantity: sweep.points.h=0p025.controllers.sd.gamma
    value: 21.6790
    source: "Table 6.2, h = 25 ms"
    rtol: 0.01
  - quantity: controllers.sd_robust.gamma
    value: 10.4220
    source: "Sect. 6.2.3, uncertain case, h = 10 ms"
    rtol: 0.01
  - quantity: controllers.book_robust.gamma
    value: 10.4220
    source: "Sect. 6.2.3: the γ the robust gain was published with"
    rtol: 0.01
  - quantity: controllers.book_nominal.gamma
    value: 8.6758
    source: "Sect. 6.2.3: the γ the nominal gain was published with"
    rtol: 0.01
    note: "as printed the gain certifies γ ≈ 225 only; see book_nominal_flipped"
  - quantity: controllers.sd.gain.0.0
    information: true
    value: 764.6
    source: "Sect. 6.2.3, nominal K, h = 10 ms"
    note: "γ-optimal gains are not unique; entries are compared for information only"
  - quantity: controllers.sd.gain.0.1
    information: true
    value: 3636.2
    source: "Sect. 6.2.3, nominal K"
    note: "as above"
  - quantity: controllers.sd.gain.0.2
    information: true
    value: -5329.2
    source: "Sect. 6.2.3, nominal K"
    note: "as above"
  - quantity: controllers.sd.gain.0.3
    information: true
    value: -543.8
    source: "Sect. 6.2.3, nominal K"
    note: "as above; the printed sign is likely wrong (book_nominal_flipped)"
  - quantity: controllers.sd_robust.gain.0.0
    information: true
    value: 1330.8
    source: "Sect. 6.2.3, robust K"
    note: "not unique; for information"
  - quantity: controllers.sd_robust.gain.0.1
    information: true
    value: 3956.4
    source: "Sect. 6.2.3, robust K"
    note: "as above"
  - quantity: controllers.sd_robust.gain.0.2
    information: true
    value: -5581.9
    source: "Sect. 6.2.3, robust K"
    note: "as above"
  - quantity: controllers.sd_robust.gain.0.3
    information: true
    value: 543.8
    source: "Sect. 6.2.3, robust K"
    note: "as above"
