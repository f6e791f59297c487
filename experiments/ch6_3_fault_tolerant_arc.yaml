# Sect. 6.3: fault-tolerant adaptive robust control of the half car, healthy actuators.
name: ch6_3_fault_tolerant_arc
title: Fault-tolerant ARC of the half car without faults (Figs. 6.11-6.19)
book_section: "6.3"
description: >
  Sect. 6.3 without actuator faults (Figs. 6.11-6.19): passive and the fault-tolerant ARC for
  the settling times Tr = 0.5, 1 and 2 s of the heave reference (6.83).
  The nonlinear half car of Sect. 4.2 with the parameters of Sect. 6.3.3 (M = 1200 kg,
  I = 600 kg m^2, g = 9.8 for the printed static loads 7513.3 / 6206.7 N, which belong to
  M = 1200 kg, not to Mmin as the text says: docs/scenarios.md Sect. 6.3), the friction
  Fl = F_phi = 50 sin(6 pi t) N that the law does not model, the road zo = 0.03 sin(6 pi t)
  under both wheels at once (as for Table 4.4: a rear delay puts the passive pitch far
  outside the figures' axes), the body starting 6 cm up. The fault-tolerant ARC (6.76)-(6.82)
  adapts M, I and each actuator's effectiveness alpha_i and stuck force beta_i by
  projection on Sect. 6.3.3's sets (M in [1000, 1500] from 1500, I in [500, 800] from 500,
  alpha in [0.5, 1] from 1, beta in [0, 500] N from 0) with Table 6.3's gains (kz = 100,
  k_phi = 10, kpz = kp_phi = 1000, gamma_alpha = gamma_beta = 1, gamma_M = 1000,
  gamma_I = 66, read as docs/scenarios.md decides). The robust constants epsilon are not in
  the book: 100 W each. They set the robust gain, which grows as |u|^2/epsilon:
  epsilon = 10 W tracks a little better but needs steps below 0.25 ms once an actuator
  dies, and integrates stably but wrongly at 0.25 ms (ch6_3_fault_2 shows epsilon = 10,
  100, 1000). Every run is repeated at half the step and must agree within 0.5 % in every
  RMS (simulation.step_check), so a step too coarse for the law stops with a message
  instead of giving numbers.
vehicle:
  model: half_car
  preset: sect_4_2
  g: 9.8
  friction_heave: {amplitude: 50.0, frequency: 3.0}
  friction_pitch: {amplitude: 50.0, frequency: 3.0}
limits:
  stroke_max: 0.1
controllers:
  passive: {type: passive, label: Passive}
  tr_0_5:
    <<: &table_6_3
      type: fault_tolerant_arc
      mass: {range: [1000.0, 1500.0], initial: 1500.0, rate: 1000.0}
      inertia: {range: [500.0, 800.0], initial: 500.0, rate: 66.0}
      effectiveness: {range: [0.5, 1.0], initial: 1.0, rate: 1.0}
      bias: {range: [0.0, 500.0], initial: 0.0, rate: 1.0}
      kz: 100.0
      kphi: 10.0
      kpz: 1000.0
      kpphi: 1000.0
      settling_time: 2.0
      friction_bound: [50.0, 50.0]
      epsilon_a: [100.0, 100.0]
      epsilon_b: [100.0, 100.0]
      fault_compensation: true
    label: "FT-ARC, Tr = 0.5 s"
    settling_time: 0.5
  tr_1_0:
    <<: *table_6_3
    label: "FT-ARC, Tr = 1 s"
    settling_time: 1.0
  tr_2_0:
    <<: *table_6_3
    label: "FT-ARC, Tr = 2 s"
inputs:
  sine: {type: sine, amplitude: 0.03, frequency: 3.0, wheelbase_delay: false, duration: 10.0}
simulation:
  dt: 0.001
  initial_state: {zc: 0.06}
  step_check: 0.005
evaluation:
  windows: {after_settling: [3.0, 10.0]}
claims:
  - statement: "The vertical motion is much smaller with the proposed controller than passive
      (Fig. 6.11)."
    source: "Sect. 6.3.3"
    checks:
      - {left: runs.tr_0_5.sine.heave.rms, op: "<", right: runs.passive.sine.heave.rms}
      - {left: runs.tr_1_0.sine.heave.rms, op: "<", right: runs.passive.sine.heave.rms}
      - {left: runs.tr_2_0.sine.heave.rms, op: "<", right: runs.passive.sine.heave.rms}
    note: "Over the whole 10 s, from the 6 cm start: with Tr = 2 s the reference itself
      takes 2 s to bring the body down, slower than the passive body falls back, and that
      transient dominates the RMS. The next claim compares the motion once every Tr has
      settled."
  - statement: "Once settled, the vertical motion of the controlled body is far below the
      passive one (Fig. 6.11, 3-10 s)."
    source: "Sect. 6.3.3"
    checks:
      - {left: runs.tr_0_5.sine.windows.after_settling.heave.rms, op: "<", scale: 0.1,
         right: runs.passive.sine.windows.after_settling.heave.rms}
      - {left: runs.tr_2_0.sine.windows.after_settling.heave.rms, op: "<", scale: 0.1,
         right: runs.passive.sine.windows.after_settling.heave.rms}
  - statement: "A smaller settling time Tr makes the displacement vanish faster (Fig. 6.11)."
    source: "Sect. 6.3.3"
    checks:
      - {left: runs.tr_0_5.sine.heave.settling_time, op: "<",
         right: runs.tr_1_0.sine.heave.settling_time}
      - {left: runs.tr_1_0.sine.heave.settling_time, op: "<",
         right: runs.tr_2_0.sine.heave.settling_time}
  - statement: "A smaller Tr asks larger accelerations of the body (Fig. 6.12)."
    source: "Sect. 6.3.3"
    checks:
      - {left: runs.tr_0_5.sine.body_acc.peak, op: ">", right: runs.tr_1_0.sine.body_acc.peak}
      - {left: runs.tr_1_0.sine.body_acc.peak, op: ">", right: runs.tr_2_0.sine.body_acc.peak}
  - statement: "The tracking errors stay small, of the order of 1e-4 m (Fig. 6.13)."
    source: "Sect. 6.3.3"
    checks:
      - {left: runs.tr_0_5.sine.traces.e1.peak, op: "<", right: 1.0e-3}
      - {left: runs.tr_2_0.sine.traces.e1.peak, op: "<", right: 1.0e-3}
  - statement: "The ride safety indexes of both wheels stay below 1 (Fig. 6.17)."
    source: "Sect. 6.3.3, (6.88)-(6.89)"
    checks:
      - {left: runs.tr_0_5.sine.tire_load_front.peak_ratio, op: "<", right: 1.0}
      - {left: runs.tr_0_5.sine.tire_load_rear.peak_ratio, op: "<", right: 1.0}
      - {left: runs.tr_2_0.sine.tire_load_front.peak_ratio, op: "<", right: 1.0}
      - {left: runs.tr_2_0.sine.tire_load_rear.peak_ratio, op: "<", right: 1.0}
  - statement: "The suspension movements stay within zmax = 0.1 m (Fig. 6.18)."
    source: "Sect. 6.3.3"
    checks:
      - {left: runs.tr_0_5.sine.stroke_front.peak_ratio, op: "<", right: 1.0}
      - {left: runs.tr_0_5.sine.stroke_rear.peak_ratio, op: "<", right: 1.0}
      - {left: runs.tr_2_0.sine.stroke_front.peak_ratio, op: "<", right: 1.0}
      - {left: runs.tr_2_0.sine.stroke_rear.peak_ratio, op: "<", right: 1.0}
