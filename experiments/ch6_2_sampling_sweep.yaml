# Sect. 6.2 beyond Table 6.2: Theorem 6.8's γmin over the sampling period h, 1–30 ms.
name: ch6_2_sampling_sweep
title: Sampled-data H∞ design against the sampling period (sweep of h)
book_section: "6.2"
description: >
  The nominal sampled-data H∞ design of Sect. 6.2 (Theorem 6.8 as printed, ε = 1, ρ = 1,
  the Table 6.1 quarter car with zmax = 0.08 m and umax = 1500 N) repeated for 30
  sampling periods h from 1 to 30 ms, each point its own design, certificate and bump
  run through the zero-order hold of that period. Table 6.2 gives γmin at five of these
  periods; the figure overlays them. A period at which the LMIs are infeasible is kept
  as a result (allow_infeasible). The experiment as written (h = 10 ms) is the report's
  nominal design, which is also the sweep's point h = 0.01.
vehicle:
  model: quarter_car
  preset: table_6_1
limits:
  stroke_max: 0.08
  force_max: 1500
controllers:
  passive: {type: passive, label: Passive}
  sd:
    type: sampled_data_hinf
    label: Sampled-data H∞ (Theorem 6.8, ε = 1)
    rho: 1.0
    allow_infeasible: true
    actuator: [{type: sampled, period: 0.01}]
inputs:
  bump: {type: bump, amplitude: 0.06, length: 5.0, speed: 12.5, duration: 2.5}
simulation:
  dt: 0.001
sweep:
  controllers: [sd]
  parameters:
    - key: controllers.sd.actuator.0.period
      name: h
      label: sampling period h
      unit: s
      range: {start: 0.001, stop: 0.030, num: 30}
published:
  - quantity: sweep.points.h=0p005.controllers.sd.gamma
    value: 8.3651
    source: "Table 6.2, h = 5 ms"
    rtol: 0.01
  - quantity: sweep.points.h=0p01.controllers.sd.gamma
    value: 8.6758
    source: "Sect. 6.2.3 and Table 6.2, h = 10 ms"
    rtol: 0.01
  - quantity: sweep.points.h=0p015.controllers.sd.gamma
    value: 9.7879
    source: "Table 6.2, h = 15 ms"
    rtol: 0.01
  - quantity: sweep.points.h=0p02.controllers.sd.gamma
    value: 12.4934
    source: "Table 6.2, h = 20 ms"
    rtol: 0.01
  - quantity: sweep.points.h=0p025.controllers.sd.gamma
    value: 21.6790
    source: "Table 6.2, h = 25 ms"
    rtol: 0.01
