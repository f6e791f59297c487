# Ch. 8: energy-regenerative, self-powered active suspension with a linear DC motor.
#
# The book names no motor. Two motors, each as the DC motor of (8.1)–(8.9):
#
# - The TB3810 tubular linear motor, datasheet DS01046 Issue C "TB motor properties" (TB
#   series of tubular linear motors; mirror https://dtsheet.com/doc/488841/etc-ds1046):
#   peak force 1522 N (the book's forces, Fig. 8.11, reach 1500 N), force constant
#   88.0 N/A (peak, sine commutation), back EMF 101.6 V/(m/s) (peak, phase to phase),
#   resistance 21.41 Ω (phase to phase, 25 °C). As a DC motor ki = kE = 88.0 N/A
#   (3/2 · 101.6/√3 = 88.0 V·s/m, so (8.7) holds) and R = (3/4) · 21.41 Ω = 16.06 Ω
#   (copper loss (3/2)·R_phase·i_peak² = R·i²): shorted damping ki²/R = 482 N·s/m, below
#   what the criterion needs for either law (the report's threshold_damping). The motor
#   that fails.
# - A design motor, not a catalogue one: ki = 88.0 N/A (the TB3810's winding constant, so
#   the same back EMF per m/s and the same capacitor voltages) and R = 2.0 Ω, i.e.
#   ki²/R = 3872 N·s/m (motor constant ki/√R = 62 N/√W against the TB3810's 22): about
#   2.5 times the threshold of (2.44) and 2.1 times that of our design, so the criterion
#   holds with a margin. A winding with 1/8 of the TB3810's resistance at the same ki needs
#   about 8 times its copper cross-section: a larger motor, of the size the criterion asks.
#
# Storage capacitor for both: the 165 F ultracapacitor module Maxwell BMOD0165 P048 (48 V
# rated; https://dtsheet.com/doc/874205/maxwell-bmod0165), started at 12 V, not at its
# rated 48 V: the circuit has no converter and charges only while ki·|v| > ec + R·|i|;
# with ki = 88 N/A, 48 V needs |v| > 0.55 m/s, which the road's stroke velocities barely
# reach, and the capacitor only drains. 12 V (0.14 m/s) is near the voltage at which the
# design motor gains most on this road under both conventions
# (ch8_self_powered_sweep.yaml shows W_C against the voltage and against ki²/R).
name: ch8_self_powered
title: Energy-regenerative self-powered suspension with a linear DC motor
book_section: "8.4"
description: >
  The Sect. 2.1 quarter car on an ISO 8608 road of roughness 256e-6 m³ (class C) at
  45 km/h (12.5 m/s) for 8 s over Table 1.1's band 0.011–2.83 m⁻¹ (0.14–35 Hz), under two
  readings of its PSD: iso_c, ISO 8608's one-sided PSD (white road velocity of intensity
  Gq̇/2), and iso_c_two_sided, the book's two-sided (1.14)/(1.16) (intensity Gq̇: twice
  the variance). Passive; the Sect. 2.1 state feedback (our design, taken through the
  cache, and the book's gain (2.44)) as an ideal active suspension; and the same laws
  through the energy-regeneration circuit of Sect. 8.3 with a 165 F capacitor at 12 V,
  driven by the TB3810 tubular motor (R = 16.06 Ω, ki = 88 N/A) or by a design motor
  (R = 2 Ω, ki = 88 N/A; the experiment file says why). The criterion (8.13) Ē_s is
  the mean power (W) the source supplies for unit-intensity white road velocity (the book
  calls it an energy consumption); it equals (R/ki²)·E[F²] + E[F·v], so a motor self-powers
  a law exactly when ki²/R exceeds the law's threshold E[F²]/(−E[F·v]), and no motor goes
  below E[F·v], nor any law on this car below the power-balance bound. W_C (8.26) is the
  energy the capacitor gives over 8 s (negative: it gained). It cannot go below the
  mechanical work ∫F·v dt, and, more tightly, below the floor of the converter-less
  circuit, which charges only while ki·|v| > ec + R·|i| (the runs' capacitor_work_floor,
  for this motor at the best constant voltage, and capacitor_work_floor_any_motor).
vehicle:
  model: quarter_car
  preset: sect_2_1
  g: 9.8
limits:
  stroke_max: 0.1
  force_max: 2500
controllers:
  passive:
    type: passive
    label: Passive
  active:
    type: from_experiment
    label: Active, Sect. 2.1 design (ours)
    experiment: ch2_1_entire_hinf.yaml
    controller: designed
  active_k_2_44:
    type: given_gain
    label: Active, K of (2.44)
    gain: [10098, 49655, -1896, 909]
  tb3810_k_2_44:
    type: given_gain
    label: "Circuit: K of (2.44), TB3810, 12 V"
    gain: [10098, 49655, -1896, 909]
    actuator:
      - {type: dc_motor_regenerative, resistance: 16.06, force_constant: 88.0,
         capacitance: 165.0, initial_voltage: 12.0}
  self_powered_k_2_44:
    type: given_gain
    label: "Circuit: K of (2.44), design motor, 12 V"
    gain: [10098, 49655, -1896, 909]
    actuator:
      - &design_motor {type: dc_motor_regenerative, resistance: 2.0, force_constant: 88.0,
                       capacitance: 165.0, initial_voltage: 12.0}
  self_powered:
    type: from_experiment
    label: "Circuit: Sect. 2.1 design (ours), design motor, 12 V"
    experiment: ch2_1_entire_hinf.yaml
    controller: designed
    actuator: [*design_motor]
inputs:
  iso_c: {type: iso8608, road_class: C, speed: 12.5, duration: 8.0, seed: 1,
          convention: one_sided}
  iso_c_two_sided: {type: iso8608, road_class: C, speed: 12.5, duration: 8.0, seed: 1,
                    convention: two_sided}
simulation:
  dt: 0.001
report:
  figure_controllers: [passive, active_k_2_44, tb3810_k_2_44, self_powered_k_2_44]
  plots:
    - name: criterion_vs_motor
      title: "Ē_s of (8.13) against the motor's shorted damping ki²/R"
      caption: >
        Ē_s = (R/ki²)·E[F²] + E[F·v] of each law's ideal closed loop for unit-intensity
        white road velocity, over motors ki²/R from a quarter to four times the law's
        threshold; below zero (dashed) the law is self-powered by the criterion. The
        TB3810's ki²/R (motor_damping in the criterion tables) lies left of both
        crossings, the design motor's right of both.
      x_label: "motor shorted damping ki²/R (N·s/m)"
      y_label: "Ē_s (W per m²/s of road-velocity intensity)"
      y_lines: [0]
      series:
        - per_controller: [self_powered_k_2_44]
          label: "K of (2.44)"
          x: controllers.{c}.dc_motor_regenerative.over_motor_damping.motor_damping
          y: controllers.{c}.dc_motor_regenerative.over_motor_damping.white_noise
        - per_controller: [self_powered]
          label: "Sect. 2.1 design (ours)"
          x: controllers.{c}.dc_motor_regenerative.over_motor_damping.motor_damping
          y: controllers.{c}.dc_motor_regenerative.over_motor_damping.white_noise
    - name: road_criterion_vs_motor
      title: "Ē_s on the road against ki²/R, K of (2.44), both conventions"
      caption: >
        Ē_s (8.11) with the road's G0 over its band: the mean power the source would
        supply on the road for the law's exact force with no series resistor. The
        two-sided reading doubles it. Dashed: zero.
      x_label: "motor shorted damping ki²/R (N·s/m)"
      y_label: "Ē_s on the road (W)"
      y_lines: [0]
      series:
        - label: "iso_c (one-sided, ISO 8608)"
          x: controllers.self_powered_k_2_44.dc_motor_regenerative.over_motor_damping.motor_damping
          y: controllers.self_powered_k_2_44.dc_motor_regenerative.over_motor_damping.iso_c
        - label: "iso_c_two_sided (two-sided, (1.14))"
          x: controllers.self_powered_k_2_44.dc_motor_regenerative.over_motor_damping.motor_damping
          y: controllers.self_powered_k_2_44.dc_motor_regenerative.over_motor_damping.iso_c_two_sided
published:
  - quantity: controllers.self_powered_k_2_44.dc_motor_regenerative.white_noise.frequency_integral
    value: -276420.0
    source: "(8.25)"
    rtol: 0.05
    note: >
      for the book's unnamed motor; ours is the design motor. No motor goes below E[F·v]
      (force_velocity_power) and no law on this car below power_balance_bound, both above
      the book's value
  - quantity: runs.self_powered_k_2_44.iso_c_two_sided.dc_motor_regenerative.capacitor_work
    value: -305.7335
    source: "(8.26)"
    rtol: 0.05
    note: >
      the book's two-sided road; below capacitor_work_floor_any_motor of this run: the
      converter-less circuit cannot store that much with any motor at any constant voltage
  - quantity: runs.self_powered_k_2_44.iso_c.dc_motor_regenerative.capacitor_work
    value: -305.7335
    source: "(8.26)"
    rtol: 0.05
    note: >
      the ISO one-sided road: below both the mechanical work and the circuit's floor of
      this run
claims:
  - statement: >
      With the design motor, K of (2.44) is self-powered by the criterion: Ē_s < 0 for
      white noise (8.25) and on the road under both conventions
    source: "(8.13), (8.25)"
    checks:
      - {left: controllers.self_powered_k_2_44.dc_motor_regenerative.white_noise.frequency_integral,
         op: "<", right: 0}
      - {left: controllers.self_powered_k_2_44.dc_motor_regenerative.iso_c.average_power,
         op: "<", right: 0}
      - {left: controllers.self_powered_k_2_44.dc_motor_regenerative.iso_c_two_sided.average_power,
         op: "<", right: 0}
    note: its ki²/R exceeds the threshold E[F²]/(−E[F·v]) of (2.44)
  - statement: >
      With the design motor, the capacitor of K of (2.44) gains energy over the 8 s:
      W_C < 0 (8.26), under both conventions
    source: "(8.26)"
    checks:
      - {left: runs.self_powered_k_2_44.iso_c.dc_motor_regenerative.capacitor_work,
         op: "<", right: 0}
      - {left: runs.self_powered_k_2_44.iso_c_two_sided.dc_motor_regenerative.capacitor_work,
         op: "<", right: 0}
  - statement: >
      With the design motor, our Sect. 2.1 design is self-powered by the criterion and its
      capacitor gains energy, under both conventions
    source: "(8.13), (8.26)"
    checks:
      - {left: controllers.self_powered.dc_motor_regenerative.white_noise.frequency_integral,
         op: "<", right: 0}
      - {left: runs.self_powered.iso_c.dc_motor_regenerative.capacitor_work,
         op: "<", right: 0}
      - {left: runs.self_powered.iso_c_two_sided.dc_motor_regenerative.capacitor_work,
         op: "<", right: 0}
  - statement: >
      With the TB3810, Ē_s > 0: K of (2.44) cannot be self-powered (8.13), and its
      capacitor loses energy over the 8 s (W_C > 0) under both conventions
    source: "(8.13), (8.26)"
    checks:
      - {left: controllers.tb3810_k_2_44.dc_motor_regenerative.white_noise.frequency_integral,
         op: ">", right: 0}
      - {left: controllers.tb3810_k_2_44.dc_motor_regenerative.threshold_damping,
         op: ">", right: controllers.tb3810_k_2_44.dc_motor_regenerative.motor_damping}
      - {left: runs.tb3810_k_2_44.iso_c.dc_motor_regenerative.capacitor_work,
         op: ">", right: 0}
      - {left: runs.tb3810_k_2_44.iso_c_two_sided.dc_motor_regenerative.capacitor_work,
         op: ">", right: 0}
    note: >
      the motor that fails: its ki²/R is below the threshold E[F²]/(−E[F·v]) of (2.44)
  - statement: >
      No motor brings Ē_s below E[F·v] of its law, and no law brings E[F·v] below the
      car's power-balance bound
    source: "(8.12); the stationary power balance of the car"
    checks:
      - {left: controllers.self_powered_k_2_44.dc_motor_regenerative.white_noise.frequency_integral,
         op: ">=", right: controllers.self_powered_k_2_44.dc_motor_regenerative.force_velocity_power}
      - {left: controllers.self_powered_k_2_44.dc_motor_regenerative.force_velocity_power,
         op: ">=", right: controllers.self_powered_k_2_44.dc_motor_regenerative.power_balance_bound}
      - {left: controllers.self_powered.dc_motor_regenerative.white_noise.frequency_integral,
         op: ">=", right: controllers.self_powered.dc_motor_regenerative.force_velocity_power}
      - {left: controllers.self_powered.dc_motor_regenerative.force_velocity_power,
         op: ">=", right: controllers.self_powered.dc_motor_regenerative.power_balance_bound}
    note: >
      the book's Ē_s of (8.25) (the published row) lies below both, so it cannot be this
      car's Ē_s for any motor or law
  - statement: >
      The capacitor's W_C is above the mechanical work ∫F·v dt and above the floor of the
      converter-less circuit, for this motor and for any motor
    source: "Sect. 8.3, (8.23)–(8.24)"
    checks:
      - {left: runs.self_powered_k_2_44.iso_c_two_sided.dc_motor_regenerative.capacitor_work,
         op: ">=", right: runs.self_powered_k_2_44.iso_c_two_sided.dc_motor_regenerative.mechanical_work}
      - {left: runs.self_powered_k_2_44.iso_c_two_sided.dc_motor_regenerative.capacitor_work,
         op: ">=", right: runs.self_powered_k_2_44.iso_c_two_sided.dc_motor_regenerative.capacitor_work_charging}
      - {left: runs.self_powered_k_2_44.iso_c_two_sided.dc_motor_regenerative.capacitor_work_charging,
         op: ">=", right: runs.self_powered_k_2_44.iso_c_two_sided.dc_motor_regenerative.capacitor_work_floor}
      - {left: runs.self_powered_k_2_44.iso_c_two_sided.dc_motor_regenerative.capacitor_work_floor,
         op: ">=", right: runs.self_powered_k_2_44.iso_c_two_sided.dc_motor_regenerative.capacitor_work_floor_any_motor}
      - {left: runs.self_powered_k_2_44.iso_c.dc_motor_regenerative.capacitor_work_charging,
         op: ">=", right: runs.self_powered_k_2_44.iso_c.dc_motor_regenerative.capacitor_work_floor}
    note: >
      on the two-sided road −∫F·v dt alone would allow the book's W_C of (8.26) (the
      published rows); the circuit's floor does not
  - statement: >
      The ratios of stroke and tire deflection to their limits stay below 1 for the
      self-powered suspension
    source: "Sect. 8.4, Figs. 8.9–8.10"
    checks:
      - {left: runs.self_powered_k_2_44.iso_c.stroke.peak_ratio, op: "<", right: 1}
      - {left: runs.self_powered_k_2_44.iso_c.tire_deflection.peak_ratio, op: "<", right: 1}
      - {left: runs.self_powered_k_2_44.iso_c_two_sided.stroke.peak_ratio, op: "<", right: 1}
      - {left: runs.self_powered_k_2_44.iso_c_two_sided.tire_deflection.peak_ratio,
         op: "<", right: 1}
  - statement: >
      The body acceleration of the self-powered suspension is close to that of the active
      one (RMS within 10 %)
    source: "Sect. 8.4, Fig. 8.8"
    checks:
      - {left: runs.self_powered_k_2_44.iso_c.body_acc.rms, op: "<=",
         right: runs.active_k_2_44.iso_c.body_acc.rms, scale: 1.1}
      - {left: runs.self_powered_k_2_44.iso_c_two_sided.body_acc.rms, op: "<=",
         right: runs.active_k_2_44.iso_c_two_sided.body_acc.rms, scale: 1.1}
      - {left: runs.self_powered.iso_c.body_acc.rms, op: "<=",
         right: runs.active.iso_c.body_acc.rms, scale: 1.1}
      - {left: runs.self_powered.iso_c_two_sided.body_acc.rms, op: "<=",
         right: runs.active.iso_c_two_sided.body_acc.rms, scale: 1.1}
    note: >
      on this road the ideal K of (2.44) itself has a larger RMS body acceleration than the
      passive car (its peak is smaller); our design's is smaller (the passive row of the
      metrics)
