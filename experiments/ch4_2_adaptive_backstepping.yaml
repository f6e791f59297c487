# Sect. 4.2: constrained adaptive backstepping of the nonlinear half car, Table 4.4.
name: ch4_2_adaptive_backstepping
title: Constrained adaptive backstepping of the half car (Table 4.4)
book_section: "4.2"
description: >
  The nonlinear half car of Sect. 4.2 (cubic springs, piece-wise dampers, g = 9.8 for the
  static tire loads 7513.3 / 6206.7 N of (4.51)) under the adaptive backstepping law
  (4.54)-(4.61): heave and pitch loops that cancel the suspension forces with the model's
  spring and damper coefficients, track the quartic reference x0(1-s)^3(1+3s), s = t/Tr,
  of (4.73)-(4.74), and adapt theta1 = 1/M, theta2 = 1/I by projection (Table 4.3:
  r = 0.001, k1..k4 = 10, theta1 in [1/1300, 1/1000], theta2 in [1/700, 1/500]; initial
  estimates 1/1100, 1/700; the plant has M = 1200, I = 600). Initial state zc = 3 cm,
  phi = 0.03 rad, z1 = z2 = 1 cm. Road zo = 0.03 sin(6 pi t) under both wheels at once,
  the reading of docs/scenarios.md (Sect. 4.2) that reproduces Table 4.4 (wheelbase_delay: false; the book
  also states V = 20 m/s, which would delay the rear wheel by (a+b)/V = 0.135 s, see
  ch4_2_model_mismatch). RMS over 0-5 s at 1 kHz.
  What the active rows measure: the law cancels the suspension forces, so with the error
  system started at zero by the reference the body follows x_r almost exactly and its
  acceleration is the reference's own, RMS = x0 Tr^-1.5 sqrt(19.2/5) = 0.1663, 0.0588,
  0.0208 m/s^2 (and rad/s^2) for Tr = 0.5, 1, 2 s (0.1669, 0.0589, 0.0208 sampled at
  1 kHz over 0-5 s). The active rows of Table 4.4 are
  properties of the reference trajectory, not of road isolation; the road reaches the
  body only through the estimate error and forces the model lacks, which
  ch4_2_model_mismatch shows.
vehicle:
  model: half_car
  preset: sect_4_2
  g: 9.8
limits:
  stroke_max: 0.1
  force_max: 5000
controllers:
  passive: {type: passive, label: Passive}
  abs_tr05:
    <<: &table_4_3
      type: adaptive_backstepping
      mass: {range: [1000.0, 1300.0], initial: 1100.0, rate: 0.001}
      inertia: {range: [500.0, 700.0], initial: 700.0, rate: 0.001}
      k1: 10.0
      k2: 10.0
      k3: 10.0
      k4: 10.0
    label: "ABS, Tr = 0.5 s"
    settling_time: 0.5
  abs_tr1:
    <<: *table_4_3
    label: "ABS, Tr = 1 s"
    settling_time: 1.0
  abs_tr2:
    <<: *table_4_3
    label: "ABS, Tr = 2 s"
    settling_time: 2.0
inputs:
  sine: {type: sine, amplitude: 0.03, frequency: 3.0, wheelbase_delay: false, duration: 5.0}
simulation:
  dt: 0.001
  engine: rk4
  initial_state: {zc: 0.03, phi: 0.03, z1: 0.01, z2: 0.01}
published:
  - {quantity: runs.passive.sine.body_acc.rms, value: 1.2146, source: "Table 4.4"}
  - {quantity: runs.passive.sine.pitch_acc.rms, value: 0.5196, source: "Table 4.4"}
  - {quantity: runs.abs_tr05.sine.body_acc.rms, value: 0.1668, source: "Table 4.4"}
  - {quantity: runs.abs_tr05.sine.pitch_acc.rms, value: 0.1705, source: "Table 4.4"}
  - {quantity: runs.abs_tr1.sine.body_acc.rms, value: 0.0587, source: "Table 4.4"}
  - {quantity: runs.abs_tr1.sine.pitch_acc.rms, value: 0.0594, source: "Table 4.4"}
  - {quantity: runs.abs_tr2.sine.body_acc.rms, value: 0.0208, source: "Table 4.4"}
  - {quantity: runs.abs_tr2.sine.pitch_acc.rms, value: 0.0208, source: "Table 4.4"}
