# Ch. 8: the capacitor energy W_C of the self-powered suspension against the motor and the
# capacitor voltage — the sweep behind the choices of ch8_self_powered.yaml.
#
# Every run is K of (2.44) through the circuit of Sect. 8.3 on the book's two-sided reading
# of the class C road (the reading under which −∫F·v dt alone would allow (8.26)'s W_C),
# with the 165 F capacitor of ch8_self_powered.yaml (Maxwell BMOD0165 P048, 48 V rated).
# Motors: ki = 88.0 N/A (the TB3810's, so the voltages mean the same stroke velocities
# ec/ki) and R from the TB3810's 16.06 Ω down to 1 Ω, each at 12 V; then the design motor
# (R = 2 Ω) at voltages from 4 V to the module's rated 48 V. The circuit depends on the motor
# only through ki²/R and ec/ki, so the R axis is the ki²/R axis at this ki.
name: ch8_self_powered_sweep
title: "Self-powered suspension: capacitor energy against the motor and the capacitor voltage"
book_section: "8.4"
description: >
  K of (2.44) on the Sect. 2.1 quarter car through the energy-regeneration circuit of
  Sect. 8.3, on the class C ISO road at 12.5 m/s for 8 s read as the book's two-sided
  PSD (1.14)/(1.16), with linear DC motors of force constant ki = 88 N/A and resistances
  R = 16.06 (the TB3810), 4, 2 (the design motor of ch8_self_powered) and 1 Ω, the
  165 F capacitor at 12 V; and the design motor with the capacitor at 4, 8, 16 and 48 V.
  For each run: W_C (8.26) (negative: the capacitor gained), its part while charging, the
  floor the converter-less circuit sets for this motor at the best constant voltage and
  for any motor, and the criterion's energy Ē_s·T on this road (what an ideal source would
  supply over the 8 s for the law's exact force with no series resistor). The criterion
  does not see the capacitor voltage; the circuit does: a low voltage charges often but
  slowly and cannot drive, a high one drives but hardly ever charges.
vehicle:
  model: quarter_car
  preset: sect_2_1
  g: 9.8
limits:
  stroke_max: 0.1
  force_max: 2500
controllers:
  r16_12v:
    type: given_gain
    label: "R = 16.06 Ω (TB3810), 12 V"
    gain: [10098, 49655, -1896, 909]
    actuator:
      - {type: dc_motor_regenerative, resistance: 16.06, force_constant: 88.0,
         capacitance: 165.0, initial_voltage: 12.0}
  r4_12v:
    type: given_gain
    label: "R = 4 Ω, 12 V"
    gain: [10098, 49655, -1896, 909]
    actuator:
      - {type: dc_motor_regenerative, resistance: 4.0, force_constant: 88.0,
         capacitance: 165.0, initial_voltage: 12.0}
  r2_12v:
    type: given_gain
    label: "R = 2 Ω (design motor), 12 V"
    gain: [10098, 49655, -1896, 909]
    actuator:
      - {type: dc_motor_regenerative, resistance: 2.0, force_constant: 88.0,
         capacitance: 165.0, initial_voltage: 12.0}
  r1_12v:
    type: given_gain
    label: "R = 1 Ω, 12 V"
    gain: [10098, 49655, -1896, 909]
    actuator:
      - {type: dc_motor_regenerative, resistance: 1.0, force_constant: 88.0,
         capacitance: 165.0, initial_voltage: 12.0}
  r2_4v:
    type: given_gain
    label: "R = 2 Ω (design motor), 4 V"
    gain: [10098, 49655, -1896, 909]
    actuator:
      - {type: dc_motor_regenerative, resistance: 2.0, force_constant: 88.0,
         capacitance: 165.0, initial_voltage: 4.0}
  r2_8v:
    type: given_gain
    label: "R = 2 Ω (design motor), 8 V"
    gain: [10098, 49655, -1896, 909]
    actuator:
      - {type: dc_motor_regenerative, resistance: 2.0, force_constant: 88.0,
         capacitance: 165.0, initial_voltage: 8.0}
  r2_16v:
    type: given_gain
    label: "R = 2 Ω (design motor), 16 V"
    gain: [10098, 49655, -1896, 909]
    actuator:
      - {type: dc_motor_regenerative, resistance: 2.0, force_constant: 88.0,
         capacitance: 165.0, initial_voltage: 16.0}
  r2_48v:
    type: given_gain
    label: "R = 2 Ω (design motor), 48 V"
    gain: [10098, 49655, -1896, 909]
    actuator:
      - {type: dc_motor_regenerative, resistance: 2.0, force_constant: 88.0,
         capacitance: 165.0, initial_voltage: 48.0}
inputs:
  iso_c_two_sided: {type: iso8608, road_class: C, speed: 12.5, duration: 8.0, seed: 1,
                    convention: two_sided}
simulation:
  dt: 0.001
report:
  figure_controllers: [r16_12v, r2_12v, r2_48v]
  plots:
    - name: capacitor_work_vs_motor
      title: "W_C (8.26) against the motor's ki²/R, capacitor at 12 V"
      caption: >
        Each point a simulated run (ki = 88 N/A, R from 16.06 Ω to 1 Ω). W_C is negative
        when the capacitor gained. Its part while charging and the circuit's floor for the
        motor at its best constant voltage bound it below; Ē_s·T is the criterion's energy
        on this road, which the circuit's W_C follows only where it makes the force (the
        series resistor adds heat, a missing force saves energy). Dashed: zero.
      x_label: "motor shorted damping ki²/R (N·s/m)"
      y_label: "energy over the 8 s (J)"
      y_lines: [0]
      series:
        - label: "W_C"
          controllers: [r16_12v, r4_12v, r2_12v, r1_12v]
          x: controllers.{c}.dc_motor_regenerative.motor_damping
          y: runs.{c}.iso_c_two_sided.dc_motor_regenerative.capacitor_work
        - label: "W_C while charging"
          controllers: [r16_12v, r4_12v, r2_12v, r1_12v]
          x: controllers.{c}.dc_motor_regenerative.motor_damping
          y: runs.{c}.iso_c_two_sided.dc_motor_regenerative.capacitor_work_charging
        - label: "circuit floor, this motor, best voltage"
          controllers: [r16_12v, r4_12v, r2_12v, r1_12v]
          x: controllers.{c}.dc_motor_regenerative.motor_damping
          y: runs.{c}.iso_c_two_sided.dc_motor_regenerative.capacitor_work_floor
        - label: "Ē_s·T on the road (criterion)"
          controllers: [r16_12v, r4_12v, r2_12v, r1_12v]
          x: controllers.{c}.dc_motor_regenerative.motor_damping
          y: controllers.{c}.dc_motor_regenerative.iso_c_two_sided.energy_over_duration
    - name: capacitor_work_vs_voltage
      title: "W_C (8.26) against the capacitor voltage, design motor (R = 2 Ω, ki = 88 N/A)"
      caption: >
        Each point a simulated run. The criterion's Ē_s·T does not depend on the voltage;
        W_C does: at a low voltage the circuit charges often but slowly, at a high one it
        drives but rarely charges (it charges only while ki·|v| > ec + R·|i|). Dashed: zero.
      x_label: "capacitor voltage ec(0) (V)"
      y_label: "energy over the 8 s (J)"
      y_lines: [0]
      series:
        - label: "W_C"
          controllers: [r2_4v, r2_8v, r2_12v, r2_16v, r2_48v]
          x: runs.{c}.iso_c_two_sided.dc_motor_regenerative.initial_voltage
          y: runs.{c}.iso_c_two_sided.dc_motor_regenerative.capacitor_work
        - label: "W_C while charging"
          controllers: [r2_4v, r2_8v, r2_12v, r2_16v, r2_48v]
          x: runs.{c}.iso_c_two_sided.dc_motor_regenerative.initial_voltage
          y: runs.{c}.iso_c_two_sided.dc_motor_regenerative.capacitor_work_charging
        - label: "Ē_s·T on the road (criterion)"
          controllers: [r2_4v, r2_8v, r2_12v, r2_16v, r2_48v]
          x: runs.{c}.iso_c_two_sided.dc_motor_regenerative.initial_voltage
          y: controllers.{c}.dc_motor_regenerative.iso_c_two_sided.energy_over_duration
    - name: force_shortfall_vs_voltage
      title: "What the voltage costs: force shortfall against the capacitor voltage"
      caption: >
        RMS of the applied minus the desired force, design motor: below the back EMF plus
        the armature drop the capacitor cannot drive the force the law asks for.
      x_label: "capacitor voltage ec(0) (V)"
      y_label: "force shortfall RMS (N)"
      series:
        - label: "force shortfall"
          controllers: [r2_4v, r2_8v, r2_12v, r2_16v, r2_48v]
          x: runs.{c}.iso_c_two_sided.dc_motor_regenerative.initial_voltage
          y: runs.{c}.iso_c_two_sided.dc_motor_regenerative.force_shortfall_rms
claims:
  - statement: >
      Only a motor whose ki²/R exceeds the law's threshold makes K of (2.44) self-powered
      by the criterion (8.13): the 4, 2 and 1 Ω motors, not the TB3810's 16.06 Ω
    source: "(8.13)"
    checks:
      - {left: controllers.r16_12v.dc_motor_regenerative.white_noise.frequency_integral,
         op: ">", right: 0}
      - {left: controllers.r4_12v.dc_motor_regenerative.white_noise.frequency_integral,
         op: "<", right: 0}
      - {left: controllers.r2_12v.dc_motor_regenerative.white_noise.frequency_integral,
         op: "<", right: 0}
      - {left: controllers.r1_12v.dc_motor_regenerative.white_noise.frequency_integral,
         op: "<", right: 0}
  - statement: >
      The capacitor gains energy (W_C < 0, (8.26)) only with a self-powered motor and a
      voltage low enough to charge: the design motor gains at 8, 12 and 16 V, not at 48 V,
      and the TB3810 loses at 12 V
    source: "(8.26), Sect. 8.3"
    checks:
      - {left: runs.r2_8v.iso_c_two_sided.dc_motor_regenerative.capacitor_work,
         op: "<", right: 0}
      - {left: runs.r2_12v.iso_c_two_sided.dc_motor_regenerative.capacitor_work,
         op: "<", right: 0}
      - {left: runs.r2_16v.iso_c_two_sided.dc_motor_regenerative.capacitor_work,
         op: "<", right: 0}
      - {left: runs.r2_48v.iso_c_two_sided.dc_motor_regenerative.capacitor_work,
         op: ">", right: 0}
      - {left: runs.r16_12v.iso_c_two_sided.dc_motor_regenerative.capacitor_work,
         op: ">", right: 0}
  - statement: >
      No run stores more than the converter-less circuit allows: what the capacitor takes
      while charging stays within the circuit's floor for its motor at the best constant
      voltage, and that within the floor for any motor, also for the strongest motor
    source: "Sect. 8.3, (8.23)–(8.24)"
    checks:
      - {left: runs.r1_12v.iso_c_two_sided.dc_motor_regenerative.capacitor_work_charging,
         op: ">=", right: runs.r1_12v.iso_c_two_sided.dc_motor_regenerative.capacitor_work_floor}
      - {left: runs.r1_12v.iso_c_two_sided.dc_motor_regenerative.capacitor_work_floor,
         op: ">=", right: runs.r1_12v.iso_c_two_sided.dc_motor_regenerative.capacitor_work_floor_any_motor}
      - {left: runs.r2_8v.iso_c_two_sided.dc_motor_regenerative.capacitor_work_charging,
         op: ">=", right: runs.r2_8v.iso_c_two_sided.dc_motor_regenerative.capacitor_work_floor}
      - {left: runs.r2_16v.iso_c_two_sided.dc_motor_regenerative.capacitor_work_charging,
         op: ">=", right: runs.r2_16v.iso_c_two_sided.dc_motor_regenerative.capacitor_work_floor}
    note: >
      ch8_self_powered compares the floor for any motor with the book's W_C (8.26)
