# Sect. 4.1 with a model error: the laws of ch4_1_terminal_sliding_mode when their model of
# the suspension force is 10 % off and a force they do not model acts on the body.
name: ch4_1_model_mismatch
title: Terminal sliding mode and PD on the bench with a model error and an unmodelled force
book_section: "4.1"
description: >
  The bench, road and controllers of ch4_1_terminal_sliding_mode, but the laws that cancel
  the suspension force (TSM and the Remark 4.11 PD) compensate it with spring and damper
  coefficients 10 % below the bench's (ks1, kn1, be, bc), and an external force
  f_delta = 0.05 sin(2 pi t) N that no law models acts on the body (the lumped disturbance
  of (4.1); a stand-in for what the bench adds: cable and bearing forces). ms0 = 2.2 kg
  against the bench's 2.45 kg, as in the book. The body starts 5 mm up (zs(0) = 0.005 m),
  off the sliding surface, so that s of (4.11) has to be driven to zero: its history and
  the time it takes to enter 2 % of its peak are shown, and the orderings of Table 4.2 are
  checked again. The plain PD has no
  model, so only the force acts on it differently from ch4_1_terminal_sliding_mode.
vehicle:
  model: quarter_car_nonlinear
  preset: table_4_1
  g: 9.81
  disturbance_force: {amplitude: 0.05, frequency: 1.0}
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
    model_params: &model_minus_10 {ks1: 810.0, kn1: 9.0, be: 7.2, bc: 6.3}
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
    model_params: *model_minus_10
inputs:
  sine: {type: sine, amplitude: 0.002, frequency: 3.0, duration: 10.0}
simulation:
  dt: 0.001
  initial_state: {zs: 0.005}
report:
  spectra: [heave]
claims:
  - statement: "With a model error the proposed controller still stabilises the vertical
      motion best."
    source: "Sect. 4.1.3 (Fig. 4.3), under a model error"
    checks:
      - {left: runs.tsm.sine.heave.rms, op: "<", right: runs.pd_cancelling.sine.heave.rms}
      - {left: runs.tsm.sine.heave.rms, op: "<", right: runs.pd.sine.heave.rms}
      - {left: runs.tsm.sine.heave.rms, op: "<", right: runs.passive.sine.heave.rms}
  - statement: "Finite time against exponential: from 5 mm the TSM law settles the body
      (into 2 % of its peak) sooner than the linear law it reduces to (Remark 4.11)."
    source: "Sect. 4.1.2 (Theorem 4.8, Remark 4.11)"
    checks:
      - {left: runs.tsm.sine.heave.settling_time, op: "<",
         right: runs.pd_cancelling.sine.heave.settling_time}
    note: "The cancelling PD is the TSM law with alpha1 = alpha2 = 1 and no switching term,
      an exponentially stable loop: under the same model error it never enters the band."
  - statement: "Body acceleration: the proposed law lowest, PD second, passive highest."
    source: "Sect. 4.1.3 (Fig. 4.5, Table 4.2), under a model error"
    checks:
      - {left: runs.tsm.sine.body_acc.rms, op: "<", right: runs.pd_cancelling.sine.body_acc.rms}
      - {left: runs.pd.sine.body_acc.rms, op: "<", right: runs.passive.sine.body_acc.rms}
  - statement: "Active suspension reduces tire deflections."
    source: "Sect. 4.1.3, Table 4.2, under a model error"
    checks:
      - {left: runs.tsm.sine.tire_deflection.rms, op: "<",
         right: runs.passive.sine.tire_deflection.rms}
      - {left: runs.pd.sine.tire_deflection.rms, op: "<",
         right: runs.passive.sine.tire_deflection.rms}
