# What a fault does to a controller not designed for one: the Sect. 2.1 design of
# ch2_1_entire_hinf with the faults of (6.74) on its actuator.
name: ch6_3_faulty_linear
title: The Sect. 2.1 H∞ design with a faulty actuator (loss of effectiveness, stuck, bias)
book_section: "2.1, 6.3"
description: >
  The gain designed in ch2_1_entire_hinf (entire-frequency constrained H-infinity state
  feedback of the Sect. 2.1 quarter car), taken through the cache, run with the fault model
  (6.74) of Sect. 6.3 on its actuator from t = 0.5 s, before the bump reaches the wheel:
  half its effectiveness lost (eta = 0.5), stuck at zero force (a dead actuator, which
  leaves the passive suspension), stuck at 500 N (the upper end of Sect. 6.3.3's beta set)
  and a 500 N bias on a working actuator. The design knows none of these: the LMIs, their
  certificate and the closed-loop norms are the healthy loop's; the runs show what the
  faults cost on the bump of ch2_1_entire_hinf (reaching the wheel at 1 s) and 30 s of its class C road.
vehicle:
  model: quarter_car
  preset: sect_2_1
  g: 9.8
limits:
  stroke_max: 0.1
  force_max: 2500
controllers:
  passive: {type: passive, label: Passive}
  healthy:
    type: from_experiment
    label: Sect. 2.1 design, healthy
    experiment: ch2_1_entire_hinf.yaml
    controller: designed
  half:
    type: from_experiment
    label: Sect. 2.1 design, 50 % effectiveness
    experiment: ch2_1_entire_hinf.yaml
    controller: designed
    actuator: [{type: faulty, time: 0.5, effectiveness: 0.5}]
  dead:
    type: from_experiment
    label: Sect. 2.1 design, stuck at 0 N
    experiment: ch2_1_entire_hinf.yaml
    controller: designed
    actuator: [{type: faulty, time: 0.5, stuck: true, stuck_value: 0.0}]
  stuck_500:
    type: from_experiment
    label: Sect. 2.1 design, stuck at 500 N
    experiment: ch2_1_entire_hinf.yaml
    controller: designed
    actuator: [{type: faulty, time: 0.5, stuck: true, stuck_value: 500.0}]
  bias_500:
    type: from_experiment
    label: Sect. 2.1 design, 500 N bias
    experiment: ch2_1_entire_hinf.yaml
    controller: designed
    actuator: [{type: faulty, time: 0.5, bias: 500.0}]
inputs:
  bump: {type: bump, amplitude: 0.06, length: 5.0, speed: 12.5, duration: 3.0, start: 1.0}
  iso_c: {type: iso8608, road_class: C, speed: 12.5, duration: 30.0, seed: 1}
simulation:
  dt: 0.001
claims:
  - statement: "A dead actuator leaves the passive suspension."
    source: "(6.74) with sigma = 1, u_bar = 0"
    checks:
      - {left: runs.dead.bump.body_acc.rms, op: "<=", scale: 1.0001,
         right: runs.passive.bump.body_acc.rms}
      - {left: runs.dead.bump.body_acc.rms, op: ">=", scale: 0.9999,
         right: runs.passive.bump.body_acc.rms}
