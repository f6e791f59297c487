# Sect. 5.1: saturated adaptive robust control with anti-windup of the half car.
name: ch5_1_saturated_arc
title: Saturated adaptive robust control with anti-windup of the half car (Sect. 5.1)
book_section: "5.1"
description: >
  The nonlinear half car of Table 5.1 (= Sect. 4.2) under the ARC law of Lemma 5.2 /
  Theorem 5.3 (5.2)-(5.17): heave and pitch loops with model compensation, the robust term
  -h^2 e2/(4 theta_min eps), projection adaptation of theta1 = 1/M and theta2 = 1/I
  (Table 5.2 gains; initial estimates 1/1250, 1/550), heave reference
  x1r = (a z2 + b z1)/(a+b) (5.23) and pitch reference 0. S1: per-actuator saturation at
  1500 N with the anti-windup compensator (linear filter (5.10), nonlinear filter
  (5.11)-(5.12)); S2: the same saturation without it; S3: no saturation. Initial state
  zc = 10 cm, phi = 0.05 rad. The disturbances d1 = d2 = sin(8 pi t) of Sect. 5.1.3 (4 Hz)
  enter (5.1) as accelerations, so they are the friction forces Fl = M sin(8 pi t) =
  1200 sin(8 pi t) N and Fphi = I sin(8 pi t) = 600 sin(8 pi t) N m of (1.6), unknown to the
  law. Road: the raised-cosine bump (5.24), hb = 2 cm, omega = 8 pi on 1 <= t <= 1.25 s,
  the rear wheel (a+b)/V = 0.135 s later at V = 20 m/s. Not in the book, chosen here:
  eps = 250 m^2/s^3 (then the unconstrained S3 command at t = 0 is uz = -6.0e4 N, as
  Fig. 5.4 shows), and the reference acceleration x1r'' as the first-order filtered
  derivative (time constant 0.01 s) of the exact x1r' = (a z2' + b z1')/(a+b) (the exact
  x1r'' would need the unsprung accelerations, hence u itself). ch5_1_sensitivity varies
  both. The book publishes figures only (Figs. 5.2-5.7); the one number in its text is
  the front suspension space's maximum, 0.16 m, which is the initial deflection
  zc + a sin(phi) = 0.16 m. limits.stroke_max 0.1 m is Sect. 4.2's (Sect. 5.1 states none).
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
  passive: {type: passive, label: Passive}
  s1:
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
    ko: 10.0
    kl: 10.0
    m: 2.0
    c_minus: 0.1
    c_plus: 100.0
    label: "S1: saturated, anti-windup"
    actuator: [{type: saturated, force_max: 1500}]
  s2:
    <<: *table_5_2
    label: "S2: saturated, no anti-windup"
    anti_windup: false
    actuator: [{type: saturated, force_max: 1500}]
  s3:
    <<: *table_5_2
    label: "S3: unconstrained"
    anti_windup: false
inputs:
  bump: {type: raised_cosine, height: 0.02, omega: 25.132741228718345, speed: 20.0,
         duration: 5.0}
simulation:
  dt: 0.001
  engine: rk4
  initial_state: {zc: 0.1, phi: 0.05}
published:
  - {quantity: runs.s1.bump.stroke_front.peak, value: 0.16,
     source: "Sect. 5.1.3 text on Fig. 5.6 (front suspension space maximum)",
     note: "the initial deflection zc(0) + a sin(phi(0))"}
