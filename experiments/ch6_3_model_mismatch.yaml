# Sect. 6.3's fault 2 where the law's model is wrong: what the exact cancellation hid.
name: ch6_3_model_mismatch
title: Fault-tolerant ARC of the half car with fault 2 and a wrong suspension model
book_section: "6.3"
description: >
  ch6_3_fault_2 (the rear actuator at 60 % from t = 6 s; systems A, B, C with Table 6.3's
  gains, Tr = 2 s, epsilon = 100 W) with a law that assumes every spring and damper
  coefficient 10 % low (kf1 = kr1 = 13500 N/m, knf1 = knr1 = 900 N/m, be = 1350 N s/m,
  bc = 1080 N s/m instead of 15000, 1000, 1500, 1200), besides the friction
  Fl = F_phi = 50 sin(6 pi t) it does not model and the mass and inertia it adapts. With
  an exact model the law cancels the suspension forces and the body follows the reference
  whatever the road, so the RMS of ch6_3_fault_2 mostly measures the reference; here the
  road reaches the body through the model error, and the robust terms (bounded by the
  friction bounds only) must hold it. Same road, start, window and step check as
  ch6_3_fault_2.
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
      model_params: {kf1: 13500.0, kr1: 13500.0, knf1: 900.0, knr1: 900.0, be: 1350.0,
                     bc: 1080.0}
    label: "System A: FT-ARC, faulty, model -10 %"
    actuator: [{type: faulty, time: 6.0, effectiveness: [1.0, 0.6]}]
  b:
    <<: *table_6_3
    label: "System B: FT-ARC, healthy, model -10 %"
  c:
    <<: *table_6_3
    label: "System C: traditional ARC, faulty, model -10 %"
    fault_compensation: false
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
  - statement: "With fault 2 and a wrong spring/damper model, system A still performs almost
      as the healthy system B."
    source: "Sect. 6.3.3, fault 2, with a model error (ours)"
    checks:
      - {left: runs.a.sine.windows.after_fault.heave.rms, op: "<=",
         right: runs.b.sine.windows.after_fault.heave.rms, scale: 1.1}
      - {left: runs.a.sine.windows.after_fault.pitch.rms, op: "<=",
         right: runs.b.sine.windows.after_fault.pitch.rms, scale: 1.1}
    note: "Read as within 10 % of B's RMS displacement after the fault (6-10 s)."
  - statement: "With a wrong model too, system A tracks better than system C after the fault."
    source: "Sect. 6.3.3, fault 2, with a model error (ours)"
    checks:
      - {left: runs.a.sine.windows.after_fault.body_acc.rms, op: "<",
         right: runs.c.sine.windows.after_fault.body_acc.rms}
      - {left: runs.a.sine.windows.after_fault.traces.e1.rms, op: "<",
         right: runs.c.sine.windows.after_fault.traces.e1.rms}
  - statement: "The ride safety indexes and suspension movements stay below 1."
    source: "Sect. 6.3.3, fault 2, with a model error (ours)"
    checks:
      - {left: runs.a.sine.tire_load_front.peak_ratio, op: "<", right: 1.0}
      - {left: runs.a.sine.tire_load_rear.peak_ratio, op: "<", right: 1.0}
      - {left: runs.a.sine.stroke_front.peak_ratio, op: "<", right: 1.0}
      - {left: runs.a.sine.stroke_rear.peak_ratio, op: "<", right: 1.0}
