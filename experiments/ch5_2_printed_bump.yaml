# Sect. 5.2 with the bump as printed (3 cm): ch5_2_constrained_arc with h0 = 0.03 m.
name: ch5_2_printed_bump
title: Constrained ARC of the bench on the printed 3 cm bump
book_section: "5.2"
description: >
  ch5_2_constrained_arc with the bump height the book prints, h0 = 3 cm (5.53). On the
  2.45 kg bench a 3 cm bump needs far more than the actuator's 4 N: both saturated laws
  sit on the limit through the bump, and the passive response leaves the axes of
  Fig. 5.10. Everything else is as in ch5_2_constrained_arc; its claims are checked again.
vehicle:
  model: quarter_car_nonlinear
  preset: table_5_3
  g: 9.81
  disturbance_force: {amplitude: 1.0, frequency: 0.15915494309189535, until: 1.0}
limits:
  stroke_max: 0.08
  force_max: 4.0
controllers:
  passive: {type: passive, label: "S1: passive"}
  s2_ideal:
    <<: &table_5_4
      type: constrained_arc
      mass: {range: [2.0, 3.0], initial: 2.0, rate: 100.0}
      settling_time: 1.0
      k11: 100.0
      L11: 0.01
      L12: 0.02
      M1: 1.6
      k21: 150.0
      k22: 100.0
      L21: 0.01
      L22: 0.02
    label: "S2: standard ARC, ideal actuator"
    robust: linear
  s2:
    <<: *table_5_4
    label: "S2: standard ARC, saturated at 4 N"
    robust: linear
    actuator: [{type: saturated}]
  s3:
    <<: *table_5_4
    label: "S3: constrained ARC, saturated at 4 N"
    robust: saturating
    actuator: [{type: saturated}]
inputs:
  bump: {type: raised_cosine, height: 0.03, omega: 25.132741228718345, start: 1.0,
         end: 1.25, duration: 5.0}
simulation:
  dt: 0.001
claims:
  - statement: "The proposed controller makes the closed loop vanish faster than the passive
      system (Fig. 5.10)."
    source: "Sect. 5.2.3"
    checks:
      - {left: runs.s3.bump.heave.settling_time, op: "<",
         right: runs.passive.bump.heave.settling_time}
  - statement: "Nearly the same tracking performance with the proposed controller as with the
      standard ARC, in spite of the input saturation."
    source: "Sect. 5.2.3"
    checks:
      - {left: runs.s3.bump.heave.rms, op: "<=", right: runs.s2_ideal.bump.heave.rms,
         scale: 1.1}
      - {left: runs.s2_ideal.bump.heave.rms, op: "<=", right: runs.s3.bump.heave.rms,
         scale: 1.1}
    note: "Within 10 % of the standard ARC with an ideal actuator, in the RMS of zs."
  - statement: "Against the standard ARC on the same saturated actuator, the constrained ARC
      settles the body sooner."
    source: "Sect. 5.2.3 (Fig. 5.10), the saturated case"
    checks:
      - {left: runs.s3.bump.heave.settling_time, op: "<", right: runs.s2.bump.heave.settling_time}
    note: "The book's S2 may be either; at 3 cm the saturation, not the law, sets the response."
  - statement: "The suspension strokes all stay within zmax = 0.08 m (Fig. 5.12)."
    source: "Sect. 5.2.3"
    checks:
      - {left: runs.passive.bump.stroke.peak_ratio, op: "<", right: 1.0}
      - {left: runs.s2.bump.stroke.peak_ratio, op: "<", right: 1.0}
      - {left: runs.s3.bump.stroke.peak_ratio, op: "<", right: 1.0}
  - statement: "The dynamic tire load stays below the static one (Fig. 5.13)."
    source: "Sect. 5.2.3"
    checks:
      - {left: runs.passive.bump.tire_load.peak_ratio, op: "<", right: 1.0}
      - {left: runs.s2.bump.tire_load.peak_ratio, op: "<", right: 1.0}
      - {left: runs.s3.bump.tire_load.peak_ratio, op: "<", right: 1.0}
  - statement: "The applied force stays within +-umax = 4 N (Fig. 5.11)."
    source: "Sect. 5.2.3"
    checks:
      - {left: runs.s3.bump.force.peak_ratio, op: "<=", right: 1.0}
      - {left: runs.s2.bump.force.peak_ratio, op: "<=", right: 1.0}
