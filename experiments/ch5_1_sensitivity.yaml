# Sect. 5.1: how the S1-vs-S2 comparison depends on the two choices the book leaves open.
name: ch5_1_sensitivity
title: Saturated ARC of the half car - sensitivity to the robust-term constant and the reference derivative
book_section: "5.1"
description: >
  The setting of ch5_1_saturated_arc (Table 5.1/5.2, initial zc = 10 cm, phi = 0.05 rad,
  d1 = d2 = sin(8 pi t) as friction 1200 N / 600 N m at 4 Hz, the 2 cm raised-cosine bump
  at V = 20 m/s, actuators saturated at 1500 N) with pairs of S1 (anti-windup) and S2
  (none) controllers over the two constants the book does not give: the robust-term
  constant eps of (5.4)/(5.14), s1 and s2 as written at 250 m^2/s^3 (the main
  experiment's) and swept over 25, 250 and 2500 m^2/s^3 (a velocity-error gain of 108, 11
  and 1.1 1/s added to k2 = 40), with the reference acceleration x1r'' from the filtered
  derivative of time constant 0.01 s; and, at eps = 250, x1r'' from a slower filter
  (0.05 s) or taken as 0. Each pair differs only in the compensator (5.10)-(5.12);
  compare them pair by pair.
vehicle:
  model: half_car
  preset: sect_4_2
  g: 9.8
  friction_heave: {amplitude: 1200.0, frequency: 4.0}
  friction_pitch: {amplitude: 600.0, frequency: 4.0}
limits:
  stroke_max: 0.1
  force_max: 1500
controllers:
  s2: &s2
    <<: &table_5_2
      type: saturated_arc
      mass: {range: [1000.0, 1300.0], initial: 1250.0, rate: 0.001}
      inertia: {range: [500.0, 700.0], initial: 550.0, rate: 0.001}
      k1: 10.0
      k2: 40.0
      k3: 10.0
      k4: 40.0
      h: 100.0
      ka: 39.0
      epsilon: 250.0
      reference_filter: 0.01
    label: "S2 (no compensator)"
    anti_windup: false
    actuator: [{type: saturated, force_max: 1500}]
  s1: &s1
    <<: *s2
    anti_windup: true
    ko: 10.0
    kl: 10.0
    m: 2.0
    c_minus: 0.1
    c_plus: 100.0
    label: "S1 (anti-windup)"
  s1_tau005: {<<: *s1, label: "S1, filter 0.05 s", epsilon: 250.0, reference_filter: 0.05}
  s2_tau005: {<<: *s2, label: "S2, filter 0.05 s", epsilon: 250.0, reference_filter: 0.05}
  s1_accel0: {<<: *s1, label: "S1, x1r'' = 0", epsilon: 250.0, reference_filter: null}
  s2_accel0: {<<: *s2, label: "S2, x1r'' = 0", epsilon: 250.0, reference_filter: null}
inputs:
  bump: {type: raised_cosine, height: 0.02, omega: 25.132741228718345, speed: 20.0,
         duration: 5.0}
sweep:
  controllers: [s1, s2]
  parameters:
    - key: [controllers.s1.epsilon, controllers.s2.epsilon]
      name: eps
      label: robust-term constant ε
      unit: m²/s³
      values: [25.0, 250.0, 2500.0]
simulation:
  dt: 0.001
  engine: rk4
  initial_state: {zc: 0.1, phi: 0.05}
