# Sect. 5.2, Figs. 5.14-5.17: the constrained ARC for Tr = 1.0, 1.5, 2.0 s from a body
# displaced by 7.5 cm, with an actuator that is not limited.
name: ch5_2_settling_time
title: Constrained ARC of the bench from 7.5 cm, for three settling times (Figs. 5.14-5.17)
book_section: "5.2"
description: >
  Figs. 5.14-5.17 start at 0.07-0.08 m with control forces of +-800 N: not the 4 N bench
  from rest of ch5_2_constrained_arc (from rest the reference (5.52) is zero for every Tr).
  This experiment runs what those figures can show: the constrained ARC of Table 5.4 on the
  same bench, road and force Fl, from zs(0) = 0.075 m (the figures start between 0.07
  and 0.08 m), with an ideal actuator, for
  Tr = 1.0, 1.5 and 2.0 s; the reference starts at the initial state. The limit umax is
  left out (no force ratio); strokes are judged against zmax = 0.08 m.
vehicle:
  model: quarter_car_nonlinear
  preset: table_5_3
  g: 9.81
  disturbance_force: {amplitude: 1.0, frequency: 0.15915494309189535, until: 1.0}
limits:
  stroke_max: 0.08
controllers:
  tr_1_0:
    <<: &table_5_4
      type: constrained_arc
      mass: {range: [2.0, 3.0], initial: 2.0, rate: 100.0}
      robust: saturating
      k11: 100.0
      L11: 0.01
      L12: 0.02
      M1: 1.6
      k21: 150.0
      k22: 100.0
      L21: 0.01
      L22: 0.02
    label: "Tr = 1.0 s"
    settling_time: 1.0
  tr_1_5:
    <<: *table_5_4
    label: "Tr = 1.5 s"
    settling_time: 1.5
  tr_2_0:
    <<: *table_5_4
    label: "Tr = 2.0 s"
    settling_time: 2.0
inputs:
  bump: {type: raised_cosine, height: 0.003, omega: 25.132741228718345, start: 1.0,
         end: 1.25, duration: 5.0}
simulation:
  dt: 0.001
  initial_state: {zs: 0.075}
claims:
  - statement: "A smaller settling time Tr asks a larger control force (Figs. 5.14-5.15)."
    source: "Sect. 5.2.3"
    checks:
      - {left: runs.tr_1_0.bump.force.peak, op: ">", right: runs.tr_1_5.bump.force.peak}
      - {left: runs.tr_1_5.bump.force.peak, op: ">", right: runs.tr_2_0.bump.force.peak}
    note: "On this bench the force is mostly the spring and damper force the law cancels,
      ks1 zs = 68 N at 7.5 cm, against ms (d2yd/dt2) of a few newtons for any of these Tr:
      the peak comes at t = 0 and barely depends on Tr. The book's +-800 N (Fig. 5.15)
      cannot be a 2.45 kg body's."
  - statement: "The vertical displacement converges as fast as Tr asks: a smaller Tr settles
      sooner (Fig. 5.14)."
    source: "Sect. 5.2.3"
    checks:
      - {left: runs.tr_1_0.bump.heave.settling_time, op: "<",
         right: runs.tr_1_5.bump.heave.settling_time}
      - {left: runs.tr_1_5.bump.heave.settling_time, op: "<",
         right: runs.tr_2_0.bump.heave.settling_time}
  - statement: "The suspension strokes stay within zmax = 0.08 m (Fig. 5.16)."
    source: "Sect. 5.2.3"
    checks:
      - {left: runs.tr_1_0.bump.stroke.peak_ratio, op: "<", right: 1.0}
      - {left: runs.tr_1_5.bump.stroke.peak_ratio, op: "<", right: 1.0}
      - {left: runs.tr_2_0.bump.stroke.peak_ratio, op: "<", right: 1.0}
