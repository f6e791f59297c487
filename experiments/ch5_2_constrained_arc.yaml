# Sect. 5.2: constrained adaptive robust control (ARC) of the quarter-car bench with a 4 N
# actuator limit, against the standard ARC and passive (Figs. 5.10-5.13).
name: ch5_2_constrained_arc
title: Constrained adaptive robust control of the bench with input saturation
book_section: "5.2"
description: >
  The quarter-car bench of Table 5.3 (ms = 2.45 kg in the assumed [2, 3] kg, mu = 1 kg:
  docs/scenarios.md Sect. 5.2), at rest at t = 0, with the actuator clipped to umax = 4 N,
  the unmodelled force Fl = sin t on 0 <= t <= 1 s (5.53) and a raised-cosine bump of 3 mm
  (omega = 8 pi on 1 <= t <= 1.25 s). The book prints a 3 cm bump, which drives the 4 N
  actuator far into saturation and puts the passive response outside the axes of
  Fig. 5.10 (+-6e-3 m); 3 mm fits the figure's axes and its +-5 N force axis, so it is the
  main case here (decision 3 of docs/scenarios.md Sect. 5.2) and ch5_2_printed_bump runs
  the printed 3 cm. Controllers, Tr = 1 s: S1 passive; S2 the standard ARC (linear robust
  terms delta1 = k11 z1, delta2 = k21 z2, docs/scenarios.md), with an ideal actuator and
  with the saturation; S3 the constrained ARC (5.29)-(5.37) with the smooth saturating
  delta1, delta2 of Figs. 5.8-5.9, saturated. Table 5.4 gains; the mass adapts in
  [2, 3] kg from 2 kg with the stabilising sign (the printed one destabilises). Several of
  the printed conditions cannot hold together: k21 = 150 > k22 = 100 against k21 <= k22;
  M2 >= 2 umax - d needs 7 N where a continuous delta2 with these breakpoints reaches
  2.5 N; Lemma 5.7's third condition has a negative right side for every reference. The
  law is run with the printed gains and claims none of those guarantees; the actuator's
  clip does the limiting (controllers.<c>.design.printed_conditions). From rest the
  reference (5.52) is identically zero for every Tr, so Tr changes nothing here; Figs.
  5.14-5.17, which start at 0.07-0.08 m with forces of +-800 N, cannot come from this 4 N
  bench: ch5_2_settling_time shows that case with an unlimited actuator. On the 3 mm bump
  no law reaches the 4 N limit (the largest command is 3.8 N) and the state stays inside
  the linear pieces of delta1, delta2, so S2 and S3, saturated or not, are the same to
  every digit: the difference between the laws appears only on the printed bump.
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
  bump: {type: raised_cosine, height: 0.003, omega: 25.132741228718345, start: 1.0,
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
