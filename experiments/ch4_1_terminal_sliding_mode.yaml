# Sect. 4.1: chattering-free terminal sliding-mode (TSM) control of the quarter-car bench
# against PD and passive, Table 4.2 and Figs. 4.3-4.8.
name: ch4_1_terminal_sliding_mode
title: Finite-time (terminal sliding mode) control of the quarter-car bench (Table 4.2)
book_section: "4.1"
description: >
  The nonlinear quarter-car bench of Table 4.1 (2.45 kg body, cubic spring, piece-wise
  damper; bf = 5 Ns/m, see docs/scenarios.md Sect. 4.1) on the road zr = 0.002 sin(6 pi t)
  for 10 s, RMS over the whole record, zmax = 0.038 m. Controllers: passive; the PD baseline
  kp = 6, kd = 5 in both structures the book leaves open - the plain position loop
  u = -(kp zs + kd zs') (N/m, N s/m: the "conventional PD controller ... traditional position
  tracking controller" of the text, shown first) and Remark 4.11's limit
  u = -phi - ms0 (kd zs' + kp zs), which cancels the suspension force; and the TSM law
  (4.18)-(4.22) with c1 = 6, c2 = 5, alpha1 = 9/23, alpha2 = 9/16, Tf = 0.1 1/s (a
  bandwidth: (4.20) is un' + Tf un = v), eta = 10 and ms0 = 2.2 kg, the sign of s estimated
  as (4.32) does by a lag over tau0 = 1 ms (the bench's sample time is not stated).
  (4.12) asks alpha1 = alpha2 / (2 - alpha2): 9/23 and 9/16 satisfy it exactly (the design's
  condition_4_12 in metrics.json).
  What the model can and cannot show. With the law's model of the suspension force exact,
  the TSM law and the cancelling PD cancel it completely: the body, at rest at t = 0,
  never moves whatever the road does and whatever ms0 is (ms zs'' = ms0 (un - ...) with
  every term zero), so their zs and zs'' are zero to rounding. Table 4.2 is a bench
  measurement, where sensors, friction and an imperfect model keep them above zero; its
  twelve numbers are set beside ours below and its orderings checked as claims.
  ch4_1_model_mismatch runs the same laws with a wrong model and an unmodelled force,
  where the sliding variable has something to do.
vehicle:
  model: quarter_car_nonlinear
  preset: table_4_1
  g: 9.81
limits:
  stroke_max: 0.038
controllers:
  passive: {type: passive, label: Passive}
  pd:
    type: pd_bench
    label: "PD, plain: u = -(kp zs + kd zs')"
    structure: plain
    kp: 6.0
    kd: 5.0
  pd_cancelling:
    type: pd_bench
    label: "PD, Remark 4.11: u = -phi - ms0 (kd zs' + kp zs)"
    structure: cancelling
    kp: 6.0
    kd: 5.0
    ms0: 2.2
  tsm:
    type: terminal_sliding_mode
    label: Terminal sliding mode
    ms0: 2.2
    c1: 6.0
    c2: 5.0
    alpha1: 0.391304347826087   # 9/23
    alpha2: 0.5625              # 9/16
    Tf: 0.1
    eta: 10.0
    tau0: 0.001
inputs:
  sine: {type: sine, amplitude: 0.002, frequency: 3.0, duration: 10.0}
simulation:
  dt: 0.001
report:
  spectra: [heave]
published:
  - {quantity: runs.passive.sine.heave.rms, value: 0.0026, source: "Table 4.2 (zs)", rtol: 0.1,
     note: "bench measurement"}
  - {quantity: runs.passive.sine.body_acc.rms, value: 0.9463, source: "Table 4.2 (zs'')",
     rtol: 0.1, note: "bench measurement"}
  - {quantity: runs.passive.sine.stroke.rms, value: 0.0023, source: "Table 4.2 (zs - zu)",
     rtol: 0.1, note: "bench measurement"}
  - {quantity: runs.passive.sine.tire_deflection.rms, value: 0.0013,
     source: "Table 4.2 (its 'zu' column holds zu - zr)", rtol: 0.1, note: "bench measurement"}
  - {quantity: runs.pd.sine.heave.rms, value: 9.3806e-4, source: "Table 4.2 (zs)", rtol: 0.1,
     note: "bench measurement; the plain PD structure"}
  - {quantity: runs.pd.sine.body_acc.rms, value: 0.3924, source: "Table 4.2 (zs'')", rtol: 0.1,
     note: "bench measurement; the plain PD structure"}
  - {quantity: runs.pd.sine.stroke.rms, value: 0.0012, source: "Table 4.2 (zs - zu)", rtol: 0.1,
     note: "bench measurement; the plain PD structure"}
  - {quantity: runs.pd.sine.tire_deflection.rms, value: 7.9749e-4,
     source: "Table 4.2 (zu - zr)", rtol: 0.1, note: "bench measurement; the plain PD structure"}
  - {quantity: runs.tsm.sine.heave.rms, value: 2.5368e-5, source: "Table 4.2 (zs)", rtol: 0.1,
     note: "bench measurement; with an exact model the law keeps the body at rest"}
  - {quantity: runs.tsm.sine.body_acc.rms, value: 0.0467, source: "Table 4.2 (zs'')",
     rtol: 0.1, note: "bench measurement; with an exact model the law keeps the body at rest"}
  - {quantity: runs.tsm.sine.stroke.rms, value: 0.0018, source: "Table 4.2 (zs - zu)",
     rtol: 0.1, note: "bench measurement"}
  - {quantity: runs.tsm.sine.tire_deflection.rms, value: 6.6686e-4,
     source: "Table 4.2 (zu - zr)", rtol: 0.1, note: "bench measurement"}
claims:
  - statement: "The proposed controller stabilises the vertical motion best (Fig. 4.3)."
    source: "Sect. 4.1.3"
    checks:
      - {left: runs.tsm.sine.heave.rms, op: "<", right: runs.pd.sine.heave.rms}
      - {left: runs.tsm.sine.heave.rms, op: "<", right: runs.passive.sine.heave.rms}
  - statement: "At the 3 Hz of the road the finite-time approach reduces the disturbance by
      almost a further 10^-2 against PD (Fig. 4.4)."
    source: "Sect. 4.1.3"
    checks:
      - {left: runs.tsm.sine.heave.rms, op: "<=", right: runs.pd.sine.heave.rms, scale: 0.1}
    note: "Read as at least one order of magnitude in the RMS of zs, which on a 3 Hz sine
      is the amplitude at 3 Hz. Holds trivially here: with an exact model zs is zero."
  - statement: "Body acceleration: the proposed law lowest, PD second, passive highest
      (Fig. 4.5, Table 4.2)."
    source: "Sect. 4.1.3"
    checks:
      - {left: runs.tsm.sine.body_acc.rms, op: "<", right: runs.pd.sine.body_acc.rms}
      - {left: runs.pd.sine.body_acc.rms, op: "<", right: runs.passive.sine.body_acc.rms}
  - statement: "The proposed controller may need a bigger suspension space than PD."
    source: "Sect. 4.1.3 (Table 4.2: zs - zu 18 against 12, x 1e-4)"
    checks:
      - {left: runs.tsm.sine.stroke.rms, op: ">", right: runs.pd.sine.stroke.rms}
    note: "Not reproduced with the plain PD, whose kp = 6 N/m and kd = 5 N s/m barely change
      the passive stroke; the cancelling PD has the TSM law's stroke (both hold the body
      still)."
  - statement: "Suspension strokes are bigger in active suspension."
    source: "Sect. 4.1.3"
    checks:
      - {left: runs.tsm.sine.stroke.rms, op: ">", right: runs.passive.sine.stroke.rms}
      - {left: runs.pd.sine.stroke.rms, op: ">", right: runs.passive.sine.stroke.rms}
    note: "Contradicted by the book's own Table 4.2 (23 passive, 12 PD, 18 TSM) and by these
      runs: holding the body still lets the wheel follow the road, which at 3 Hz, the body
      mode of the bench, moves the suspension less than the resonating passive body does."
  - statement: "Active suspension reduces tire deflections."
    source: "Sect. 4.1.3, Table 4.2"
    checks:
      - {left: runs.tsm.sine.tire_deflection.rms, op: "<",
         right: runs.passive.sine.tire_deflection.rms}
      - {left: runs.pd.sine.tire_deflection.rms, op: "<",
         right: runs.passive.sine.tire_deflection.rms}
  - statement: "The suspension strokes stay within zmax = 0.038 m."
    source: "Sect. 4.1.3"
    checks:
      - {left: runs.tsm.sine.stroke.peak_ratio, op: "<", right: 1.0}
      - {left: runs.pd.sine.stroke.peak_ratio, op: "<", right: 1.0}
      - {left: runs.passive.sine.stroke.peak_ratio, op: "<", right: 1.0}
