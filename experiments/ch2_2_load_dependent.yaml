# Sect. 2.2: multi-objective load-dependent state feedback (Gao, Lam and Wang) and the
# constant-gain design it is compared with (Chen, Sun and Guo, 2003): Table 2.3.
name: ch2_2_load_dependent
title: Load-dependent versus constant-gain multi-objective control (Table 2.3)
book_section: "2.2"
description: >
  The body mass varies with the load, ms = 320 + λ kg, |λ| ≤ λ̄. For each λ̄ of Table 2.3
  (32, 64, 96, 128, 144 kg) two state feedbacks minimise the bound γ1 on the H2 norm of
  w → z̈s subject to ‖Tl‖G ≤ 1 (stroke/zmax, tire deflection/static deflection, u/umax:
  the peak of each per unit road energy) and closed-loop poles in the strip
  −38 < Re s < −2 over the whole range of ms: the load-dependent gain
  K(ms) = (Σ αi K̄i)(Σ αi P̄i)⁻¹ of (2.104)–(2.106), from a Lyapunov matrix affine in α
  with the slack relaxation (2.88)–(2.102) (ld), and one gain from a common Lyapunov
  matrix (cg, after Chen et al.). Both are written at λ̄ = 64 and swept over the five λ̄
  (the sweep's points lbar=32 … lbar=144, each the two designs with their certificates
  and runs); sweep.points.lbar=<λ̄>.controllers.<name>.gamma is the guaranteed γ1 of
  Table 2.3. Each design re-checks its LMIs in original coordinates and then,
  independently, the closed loop with K(ms) at nine loads on [−λ̄, λ̄]
  (lmi.over_load_range: ‖T1‖2, ‖Tl‖G/limit, poles). At λ̄ = 144 the constant-gain
  design is infeasible, as in the book: it has status infeasible at point lbar=144 and no
  published row (the book's "Infeasible" is not a number). The road velocity w = żr is
  white noise: Bw is multiplied by 2π·n0·√(G0·V) = 0.0779 (G0 = 512e−6 m³,
  n0 = 0.1 m⁻¹, V = 30 m/s; the designs' disturbance_scale). The text does not state
  this scaling; with it the printed P̄i match the closed-loop Gramians (P̄(4,4) ≈ 1) and
  Table 2.3 is reproduced. It makes 4π²G0n0²V a two-sided density, twice the power of the
  ISO 8608 road of the same G0 (whose one-sided PSD is 4π²G0n0²V), so the simulated RMS
  on the ISO road below is ≈ 1/√2 of the H2 norm (derived.iso_rms_over_h2). Table 2.1 is
  on a missing page; we take ct = 0 (no tire damping): it reproduces the load-dependent
  row within 0.5 % (the sect_2_1 preset's ct = 10 N·s/m gives γ1 1.5–2 % lower) and the
  printed P̄1 within 0.001 in every entry but P̄1(4,4) (1.028 against 1.003). The
  constant-gain row comes out 2–5 % below Chen et al.'s numbers (our common-Lyapunov
  design is less conservative than the published one, whose formulation we do not have);
  its ordering against the load-dependent row and its infeasibility at 144 are
  reproduced. book_64 is the book's λ̄ = 64 controller, P̄1, P̄2, K̄1, K̄2 as printed with
  the printing slips read symmetrically (P̄1(3,2) = 0.0006, P̄2(1,3) = −0.0141,
  P̄2(1,4) = −0.0026): rounded to four decimals the matrices no longer satisfy the LMIs
  (status given, no γ; lmi.vertex_margins shows (2.78) failing at ms = 256 and (2.82) at
  both vertices),
  but the closed loop with its K(ms) meets every objective at every load checked. Its
  K(ms) is sensitive to that rounding: P̄1 as printed has condition number 1.3e4 (smallest
  eigenvalue 8e−5), and K̄1P̄1⁻¹ at λ = −64 has K3 = −278 N·s/m where ours is −1126 (the
  gain plots: book_64's K3 jumps to −1089 at λ = −48). The
  variants are λ = ±64 (λ = 0 is the nominal vehicle); for λ̄ = 32 they lie outside the
  design range, where α is clipped to the nearest vertex and nothing is guaranteed.
  Inputs: the ISO 8608 road of Gq(n0) = 512e−6 m³ at 30 m/s (band-limited white road
  velocity) and a 5 cm bump, whose road energy (‖żr‖2 ≈ 0.27 m/s) exceeds the 0.078 m/s
  for which ‖Tl‖G ≤ 1 guarantees the peak limits: its ratios test beyond the guarantee.
  On the random road ‖Tl‖G ≤ 1 bounds RMS ratios (for a scalar output ‖Tl‖G is its RMS
  under the design's white noise), not peaks, so peaks above the limits are expected.
vehicle:
  model: quarter_car
  preset: sect_2_1
  g: 9.8
  params: {ct: 0.0}
limits:
  stroke_max: 0.08
  force_max: 1000
controllers:
  passive: {type: passive, label: Passive}
  ld: {<<: &sect_2_2 {road_roughness: 512.0e-6, speed: 30.0,
                        pole_region: {kind: strip, left: -38.0, right: -2.0}},
       type: load_dependent_h2, label: "Load-dependent", load_range: 64}
  cg: {<<: *sect_2_2, type: constant_gain_h2, label: "Constant gain", load_range: 64,
       allow_infeasible: true}
  book_64:
    <<: *sect_2_2
    type: load_dependent_h2
    label: "Book's load-dependent, λ̄ = 64"
    load_range: 64
    given:
      P_bar:
        - [[0.0030, -0.0002, -0.0095, -0.0034],
           [-0.0002, 0.0002, 0.0006, -0.0030],
           [-0.0095, 0.0006, 0.0311, 0.0038],
           [-0.0034, -0.0030, 0.0038, 1.0027]]
        - [[0.0046, -0.0001, -0.0141, -0.0026],
           [-0.0001, 0.0002, 0.0008, -0.0032],
           [-0.0141, 0.0008, 0.1038, 0.0027],
           [-0.0026, -0.0032, 0.0027, 0.9664]]
      K_bar:
        - [51.2114, -1.5133, -160.3566, -393.0366]
        - [58.1277, -0.6991, -243.2434, -263.5746]
sweep:
  controllers: [ld, cg]
  parameters:
    - key: [controllers.ld.load_range, controllers.cg.load_range]
      name: lbar
      label: load range λ̄
      unit: kg
      values: [32, 64, 96, 128, 144]
report:
  figure_controllers: [passive, ld, cg]
  plots:
    - name: h2_vs_load
      title: "‖T1‖2 of w → z̈s versus the load λ"
      caption: >
        Computed for the closed loop with K(ms) of (2.104) at each λ, independently of the
        LMI (Gramian of the closed loop, w the design's white road velocity), each design
        over its own range [−λ̄, λ̄]; the LMI guarantees ‖T1‖2 < γ1 (Table 2.3).
        Solid: load-dependent; dashed: constant gain.
      x_label: "load λ (kg), ms = 320 + λ"
      y_label: "‖T1‖2 (m/s²)"
      series:
        - label: "Load-dependent, λ̄ = {k} kg"
          per_key: &loads ["32", "64", "96", "128", "144"]
          x: sweep.points.lbar={k}.controllers.ld.lmi.over_load_range.load
          y: sweep.points.lbar={k}.controllers.ld.lmi.over_load_range.h2
        - label: "Constant gain, λ̄ = {k} kg"
          per_key: *loads
          x: sweep.points.lbar={k}.controllers.cg.lmi.over_load_range.load
          y: sweep.points.lbar={k}.controllers.cg.lmi.over_load_range.h2
    - name: peak_ratios_vs_load
      title: "‖Tl‖G / limit versus the load λ (λ̄ = 64)"
      caption: >
        The generalised-H2 norms of w → x1, x2, u divided by their limits x1max = 0.08 m,
        x2max = (ms + mu)g/kt at each ms, umax = 1000 N, computed for the closed loop at
        each λ, independently of the LMI; the LMI guarantees each below 1 (dashed).
        Solid: stroke; dashed: tire deflection; dotted: force.
      x_label: "load λ (kg), ms = 320 + λ"
      y_label: "‖Tl‖G / limit"
      y_lines: [1]
      series:
        - label: "{label}: stroke"
          per_controller: [ld, cg]
          x: controllers.{c}.lmi.over_load_range.load
          y: controllers.{c}.lmi.over_load_range.peak_ratio.stroke
        - label: "{label}: tire deflection"
          per_controller: [ld, cg]
          x: controllers.{c}.lmi.over_load_range.load
          y: controllers.{c}.lmi.over_load_range.peak_ratio.tire_deflection
        - label: "{label}: force"
          per_controller: [ld, cg]
          x: controllers.{c}.lmi.over_load_range.load
          y: controllers.{c}.lmi.over_load_range.peak_ratio.force
    - name: gain_1
      title: "Gain K1(ms) on x1 = zs − zu versus the load λ (λ̄ = 64)"
      caption: &gain_caption >
        The entry of K(ms) = (Σ αi K̄i)(Σ αi P̄i)⁻¹ of (2.104), the gain the closed loop
        runs at each λ (the constant-gain design's is the same at every load; book_64:
        K(ms) from the book's printed P̄i, K̄i).
      x_label: "load λ (kg), ms = 320 + λ"
      y_label: "K1 (N/m)"
      series:
        - per_controller: &gain_controllers [ld, cg, book_64]
          x: controllers.{c}.lmi.over_load_range.load
          y: controllers.{c}.lmi.over_load_range.gain.*.0.0
    - name: gain_2
      title: "Gain K2(ms) on x2 = zu − zr versus the load λ (λ̄ = 64)"
      caption: *gain_caption
      x_label: "load λ (kg), ms = 320 + λ"
      y_label: "K2 (N/m)"
      series:
        - per_controller: *gain_controllers
          x: controllers.{c}.lmi.over_load_range.load
          y: controllers.{c}.lmi.over_load_range.gain.*.0.1
    - name: gain_3
      title: "Gain K3(ms) on x3 = żs versus the load λ (λ̄ = 64)"
      caption: *gain_caption
      x_label: "load λ (kg), ms = 320 + λ"
      y_label: "K3 (N·s/m)"
      series:
        - per_controller: *gain_controllers
          x: controllers.{c}.lmi.over_load_range.load
          y: controllers.{c}.lmi.over_load_range.gain.*.0.2
    - name: gain_4
      title: "Gain K4(ms) on x4 = żu versus the load λ (λ̄ = 64)"
      caption: *gain_caption
      x_label: "load λ (kg), ms = 320 + λ"
      y_label: "K4 (N·s/m)"
      series:
        - per_controller: *gain_controllers
          x: controllers.{c}.lmi.over_load_range.load
          y: controllers.{c}.lmi.over_load_range.gain.*.0.3
    - name: poles
      title: "Closed-loop poles at nine loads λ on [−64, 64] and the strip −38 < Re s < −2"
      caption: >
        All poles of A + B K(ms) at λ = −64, −48, …, 64 kg, computed for the closed loop
        at each λ, independently of the LMI; the region ℘(−38, −2) of (2.82)–(2.83)
        between the dashed lines.
      kind: scatter
      x_label: "Re s (1/s)"
      y_label: "Im s (rad/s)"
      x_lines: [-38, -2]
      series:
        - per_controller: [ld]
          x: controllers.{c}.lmi.over_load_range.poles_real
          y: controllers.{c}.lmi.over_load_range.poles_imag
        - per_controller: [cg]
          x: controllers.{c}.lmi.over_load_range.poles_real
          y: controllers.{c}.lmi.over_load_range.poles_imag
variants:
  lambda_minus_64: {ms: 256.0}
  lambda_plus_64: {ms: 384.0}
inputs:
  iso: {type: iso8608, roughness: 5.12e-4, speed: 30.0, duration: 30.0, seed: 1}
  bump: {type: bump, amplitude: 0.05, length: 5.0, speed: 30.0, start: 0.2, duration: 2.0}
simulation:
  dt: 0.001
evaluation:
  band_hz: [4, 8]
  derived:
    - name: iso_rms_over_h2
      numerator: runs.ld.iso.body_acc.rms
      denominator: controllers.ld.lmi.over_load_range.h2.4
      note: "RMS of z̈s on the ISO road / ‖T1‖2 at λ = 0 under the design's white noise: 1/√2 = 0.7071 expected"
published:
  - quantity: sweep.points.lbar=32.controllers.ld.gamma
    value: 2.2608
    source: "Table 2.3, load-dependent (λ̄ = 32 kg)"
    rtol: 0.01
  - quantity: sweep.points.lbar=64.controllers.ld.gamma
    value: 2.7256
    source: "Table 2.3, load-dependent (λ̄ = 64 kg)"
    rtol: 0.01
    note: "γ1* of Sect. 2.2.3"
  - quantity: sweep.points.lbar=96.controllers.ld.gamma
    value: 3.4386
    source: "Table 2.3, load-dependent (λ̄ = 96 kg)"
    rtol: 0.01
  - quantity: sweep.points.lbar=128.controllers.ld.gamma
    value: 4.5863
    source: "Table 2.3, load-dependent (λ̄ = 128 kg)"
    rtol: 0.01
  - quantity: sweep.points.lbar=144.controllers.ld.gamma
    value: 5.4659
    source: "Table 2.3, load-dependent (λ̄ = 144 kg)"
    rtol: 0.01
  - quantity: sweep.points.lbar=32.controllers.cg.gamma
    value: 2.5739
    source: "Table 2.3, Chen et al. (λ̄ = 32 kg)"
    rtol: 0.01
    note: "our common-Lyapunov design is less conservative than the published one"
  - quantity: sweep.points.lbar=64.controllers.cg.gamma
    value: 3.2689
    source: "Table 2.3, Chen et al. (λ̄ = 64 kg)"
    rtol: 0.01
    note: "our common-Lyapunov design is less conservative than the published one"
  - quantity: sweep.points.lbar=96.controllers.cg.gamma
    value: 4.2967
    source: "Table 2.3, Chen et al. (λ̄ = 96 kg)"
    rtol: 0.01
    note: "our common-Lyapunov design is less conservative than the published one"
  - quantity: sweep.points.lbar=128.controllers.cg.gamma
    value: 5.9526
    source: "Table 2.3, Chen et al. (λ̄ = 128 kg)"
    rtol: 0.01
    note: "our common-Lyapunov design is less conservative than the published one"
