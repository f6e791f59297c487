# Sect. 6.3, fault 2: the rear actuator loses 40 % of its effectiveness at t = 6 s.
name: ch6_3_fault_2
title: Fault-tolerant ARC of the half car, rear actuator at 60 % from 6 s (Figs. 6.25-6.29)
book_section: "6.3"
description: >
  Sect. 6.3, fault 2 (Figs. 6.25-6.29): Tr = 2 s; from t = 6 s the rear actuator delivers
  60 % of its command (eta2 = 0.6, inside the assumed set). Systems A (fault-tolerant ARC,
  faulty), B (healthy) and C (traditional ARC, faulty) as for fault 1, compared after the
  fault (window after_fault, 6-10 s), and system A with epsilon = 10 and 1000 W beside the
  100 W of the others: the sensitivity to the constant the book leaves open.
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
  a:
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
    label: "System A: FT-ARC, faulty"
    actuator: [{type: faulty, time: 6.0, effectiveness: [1.0, 0.6]}]
  b:
    <<: *table_6_3
    label: "System B: FT-ARC, healthy"
  c:
    <<: *table_6_3
    label: "System C: traditional ARC, faulty"
    fault_compensation: false
    actuator: [{type: faulty, time: 6.0, effectiveness: [1.0, 0.6]}]
  a_eps_10:
    <<: *table_6_3
    label: "System A, epsilon = 10 W"
    epsilon_a: [10.0, 10.0]
    epsilon_b: [10.0, 10.0]
    actuator: [{type: faulty, time: 6.0, effectiveness: [1.0, 0.6]}]
  a_eps_1000:
    <<: *table_6_3
    label: "System A, epsilon = 1000 W"
    epsilon_a: [1000.0, 1000.0]
    epsilon_b: [1000.0, 1000.0]
    actuator: [{type: faulty, time: 6.0, effectiveness: [1.0, 0.6]}]
inputs:
  sine: {type: sine, amplitude: 0.03, frequency: 3.0, wheelbase_delay: false, duration: 10.0}
simulation:
  dt: 0.001
  initial_state: {zc: 0.06}
  step_check: 0.005
evaluation:
  windows: {after_fault: [6.0, 10.0]}
claims:
  - statement: "With fault 2, system A performs almost as the healthy system B (Figs.
      6.25-6.29)."
    source: "Sect. 6.3.3, fault 2"
    checks:
      - {left: runs.a.sine.windows.after_fault.heave.rms, op: "<=",
         right: runs.b.sine.windows.after_fault.heave.rms, scale: 1.1}
      - {left: runs.a.sine.windows.after_fault.pitch.rms, op: "<=",
         right: runs.b.sine.windows.after_fault.pitch.rms, scale: 1.1}
    note: "Read as within 10 % of B's RMS displacement after the fault (6-10 s)."
  - statement: "System A tracks better than system C after the fault."
    source: "Sect. 6.3.3, fault 2"
    checks:
      - {left: runs.a.sine.windows.after_fault.body_acc.rms, op: "<",
         right: runs.c.sine.windows.after_fault.body_acc.rms}
      - {left: runs.a.sine.windows.after_fault.traces.e1.rms, op: "<",
         right: runs.c.sine.windows.after_fault.traces.e1.rms}
  - statement: "The ride safety indexes and suspension movements stay below 1."
    source: "Sect. 6.3.3, fault 2"
    checks:
      - {left: runs.a.sine.tire_load_front.peak_ratio, op: "<", right: 1.0}
      - {left: runs.a.sine.tire_load_rear.peak_ratio, op: "<", right: 1.0}
      - {left: runs.a.sine.stroke_front.peak_ratio, op: "<", right: 1.0}
      - {left: runs.a.sine.stroke_rear.peak_ratio, op: "<", right: 1.0}
