# Sect. 4.2's adaptive backstepping where something can reach the body: wrong mass and
# inertia, unmodelled friction, a wrong spring/damper model, the rear wheel delayed.
name: ch4_2_model_mismatch
title: Adaptive backstepping of the half car with model mismatch and friction
book_section: "4.2, 6.3"
description: >
  The law of ch4_2_adaptive_backstepping (Table 4.3 gains, Tr = 1 s, initial estimates
  M = 1100 kg, I = 700 kg m^2, projection sets M in [1000, 1300], I in [500, 700]) on
  plants it does not know: the nominal M = 1200, I = 600 and the variants light
  (M = 1000, I = 500, the lower ends of the sets), heavy (1300, 700, the upper ends) and
  outside (1500, 800, beyond the sets: the estimates cannot reach them). Every run
  carries the friction of Sect. 6.3, Fl = 50 sin(6 pi t) N and Fphi = 50 sin(6 pi t) N m
  (1.6), which the law does not model and has no robust term against. Two roads: the
  3 cm, 3 Hz sine under both wheels at once (the Table 4.4 reading) and the same road at
  the book's V = 20 m/s, the rear wheel (a+b)/V = 0.135 s behind the front. The law
  cancels the suspension forces with the model's coefficients, so the road reaches the
  body only where that model is wrong: abs_tr1 knows the springs and dampers exactly
  (as the book assumes), abs_tr1_model10 assumes every spring and damper coefficient
  10 % low. In ch4_2_adaptive_backstepping (exact model, no friction) the body
  acceleration once the reference has settled is ~2e-6 m/s^2; here the late response is
  what the law lets through (friction alone would accelerate the free body by
  0.04 m/s^2).
vehicle:
  model: half_car
  preset: sect_4_2
  g: 9.8
  friction_heave: {amplitude: 50.0, frequency: 3.0}
  friction_pitch: {amplitude: 50.0, frequency: 3.0}
limits:
  stroke_max: 0.1
  force_max: 5000
variants:
  light: {M: 1000.0, I: 500.0}
  heavy: {M: 1300.0, I: 700.0}
  outside: {M: 1500.0, I: 800.0}
controllers:
  passive: {type: passive, label: Passive}
  abs_tr1:
    <<: &table_4_3
      type: adaptive_backstepping
      mass: {range: [1000.0, 1300.0], initial: 1100.0, rate: 0.001}
      inertia: {range: [500.0, 700.0], initial: 700.0, rate: 0.001}
      k1: 10.0
      k2: 10.0
      k3: 10.0
      k4: 10.0
    label: "ABS, Tr = 1 s"
    settling_time: 1.0
  abs_tr1_model10:
    <<: *table_4_3
    label: "ABS, Tr = 1 s, springs/dampers -10 %"
    settling_time: 1.0
    model_params: {kf1: 13500.0, kr1: 13500.0, knf1: 900.0, knr1: 900.0, be: 1350.0,
                   bc: 1080.0}
inputs:
  sine: {type: sine, amplitude: 0.03, frequency: 3.0, wheelbase_delay: false, duration: 5.0}
  sine_v20: {type: sine, amplitude: 0.03, frequency: 3.0, speed: 20.0, duration: 5.0}
simulation:
  dt: 0.001
  engine: rk4
  initial_state: {zc: 0.03, phi: 0.03, z1: 0.01, z2: 0.01}
