# The paper's finite-element seat arrangement (Laananen, "Seat Model", Fig. 7) under the
# conditions of its CAMI sled series (cases/cami-sled.yaml): a pan of membrane elements inside a
# frame of 16 beam elements (5 x 5 pan nodes), a back of two side members joined at their tops by a
# rigid crossmember, and a supporting structure of four legs with side, lateral and cross tubes,
# pinned to the floor at four track studs. The paper gives the arrangement, not the dimensions:
# the dimensions below are those of a typical light-aircraft seat (pan 0.45 m x 0.45 m, back
# 0.55 m reclined 10 deg, pan 0.43 m above the floor) and the members are 1.5 in x 0.120 in 6061-T6
# tubes (the seat module's fixture, tests/seat/paper_like_seat.hpp, has 1 in tubes). Not a real seat: the example of how
# a designer puts a seat in. The same case with `seat.type: rigid` is the bench's reference.
# Everything else is cami-sled's, with its sources.
name: fe-seat-example
description: >-
  The paper's finite-element seat arrangement (16-beam pan frame, two-beam back with a rigid
  crossmember, legs and braces) under the CAMI sled conditions: 50th dummy, lap + diagonal belt,
  13.4 m/s, 21 g / 0.1 s longitudinal half-sine.
simulation:
  duration: 0.2 s          # covers the pulse (0.1 s) and the occupant's rebound
  output_interval: 0.5 ms
  # As cami-sled: Dormand-Prince (the paper used Adams-Moulton).
  integrator: dormand_prince
crash:
  pulse:
    shape: half_sine       # "approximately a half-sine wave" (paper)
    peak: 21 g             # paper
    duration: 0.1 s        # paper
    direction: {azimuth: 0 deg, elevation: 0 deg}   # longitudinal (paper)
  # The paper's 13.4 m/s impact speed; 21 g / 0.1 s removes 2AT/pi = 13.1 m/s of it (the two are
  # consistent to 2 %, data.md 6.1), so the sled is left moving at 0.3 m/s.
  initial_velocity: {x: 13.4 m/s, y: 0, z: 0}
occupant:
  type: hybrid2_50th       # "50th percentile dummy" (paper); Part 572 Subpart B
  position:
    # Assumption: upright seated posture against a back reclined 10 deg (below); arms along the
    # torso, forearms on the thighs, lower legs vertical (the paper's reference position).
    pelvis_pitch: -10 deg
    chest_pitch: -10 deg
    head_pitch: 0 deg
    upper_arm_pitch: -10 deg
    forearm_pitch: 10 deg
    thigh_pitch: 0 deg
    leg_pitch: 0 deg
  settle_time: 0.2 s
seat:
  type: finite_element
  reference_point: [0, 0, 0]
  pan_angle: 0 deg         # the pan frame below is flat
  back_angle: 10 deg       # as cami-sled; the back side members below follow it
  floor_height: 0.43 m     # as cami-sled; the feet of the legs are on this floor
  structure:
    materials:
      # 6061-T6 aluminium tube, nominal handbook values (MIL-HDBK-5 style, as the seat module's
      # tests): E 68.9 GPa, nu 0.33, tensile yield 241 MPa, 2700 kg/m^3.
      - {name: al6061, youngs_modulus: 68.9 GPa, poisson_ratio: 0.33, yield_strength: 241 MPa, density: 2700 kg/m^3}
    sections:
      # Assumption: 1.5 in x 0.120 in round tube; it stays elastic (reactions up to about 9 kN per
      # stud). With 1 in x 0.065 in tubes (the seat module's fixture) it stays elastic too; with
      # 3/4 in x 0.049 in it hinges at the rear pan corners under the lap-belt loads and
      # collapses at about 0.036 s (at 12 g it yields and survives: tests/sim/seat_coupling_test.cpp).
      - {name: tube, shape: round_tube, diameter: 38.1 mm, wall: 3.05 mm}
    # Node coordinates in aircraft axes: the pan frame in the pan cushion plane (z = 0; the
    # cushion's thickness is in its force-deflection curve), pan rear edge at the seat reference point.
    nodes:
      - {name: pan_00, position: [0.0000 m, -0.2250 m, 0.0000 m]}
      - {name: pan_01, position: [0.0000 m, -0.1125 m, 0.0000 m]}
      - {name: pan_02, position: [0.0000 m, 0.0000 m, 0.0000 m]}
      - {name: pan_03, position: [0.0000 m, 0.1125 m, 0.0000 m]}
      - {name: pan_04, position: [0.0000 m, 0.2250 m, 0.0000 m]}
      - {name: pan_10, position: [0.1125 m, -0.2250 m, 0.0000 m]}
      - {name: pan_11, position: [0.1125 m, -0.1125 m, 0.0000 m]}
      - {name: pan_12, position: [0.1125 m, 0.0000 m, 0.0000 m]}
      - {name: pan_13, position: [0.1125 m, 0.1125 m, 0.0000 m]}
      - {name: pan_14, position: [0.1125 m, 0.2250 m, 0.0000 m]}
      - {name: pan_20, position: [0.2250 m, -0.2250 m, 0.0000 m]}
      - {name: pan_21, position: [0.2250 m, -0.1125 m, 0.0000 m]}
      - {name: pan_22, position: [0.2250 m, 0.0000 m, 0.0000 m]}
      - {name: pan_23, position: [0.2250 m, 0.1125 m, 0.0000 m]}
      - {name: pan_24, position: [0.2250 m, 0.2250 m, 0.0000 m]}
      - {name: pan_30, position: [0.3375 m, -0.2250 m, 0.0000 m]}
      - {name: pan_31, position: [0.3375 m, -0.1125 m, 0.0000 m]}
      - {name: pan_32, position: [0.3375 m, 0.0000 m, 0.0000 m]}
      - {name: pan_33, position: [0.3375 m, 0.1125 m, 0.0000 m]}
      - {name: pan_34, position: [0.3375 m, 0.2250 m, 0.0000 m]}
      - {name: pan_40, position: [0.4500 m, -0.2250 m, 0.0000 m]}
      - {name: pan_41, position: [0.4500 m, -0.1125 m, 0.0000 m]}
      - {name: pan_42, position: [0.4500 m, 0.0000 m, 0.0000 m]}
      - {name: pan_43, position: [0.4500 m, 0.1125 m, 0.0000 m]}
      - {name: pan_44, position: [0.4500 m, 0.2250 m, 0.0000 m]}
      - {name: back_left_1, position: [-0.0318 m, 0.2250 m, 0.1805 m]}
      - {name: back_left_2, position: [-0.0637 m, 0.2250 m, 0.3611 m]}
      - {name: back_top_left, position: [-0.0955 m, 0.2250 m, 0.5416 m]}
      - {name: back_right_1, position: [-0.0318 m, -0.2250 m, 0.1805 m]}
      - {name: back_right_2, position: [-0.0637 m, -0.2250 m, 0.3611 m]}
      - {name: back_top_right, position: [-0.0955 m, -0.2250 m, 0.5416 m]}
      - {name: foot_rear_right, position: [0.0000 m, -0.2250 m, -0.4300 m]}
      - {name: leg_rear_right_mid, position: [0.0000 m, -0.2250 m, -0.2150 m]}
      - {name: foot_rear_left, position: [0.0000 m, 0.2250 m, -0.4300 m]}
      - {name: leg_rear_left_mid, position: [0.0000 m, 0.2250 m, -0.2150 m]}
      - {name: foot_front_right, position: [0.4500 m, -0.2250 m, -0.4300 m]}
      - {name: leg_front_right_mid, position: [0.4500 m, -0.2250 m, -0.2150 m]}
      - {name: foot_front_left, position: [0.4500 m, 0.2250 m, -0.4300 m]}
      - {name: leg_front_left_mid, position: [0.4500 m, 0.2250 m, -0.2150 m]}
    beams:
      - {nodes: pan_00 pan_10, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_04 pan_14, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_00 pan_01, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_40 pan_41, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_10 pan_20, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_14 pan_24, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_01 pan_02, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_41 pan_42, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_20 pan_30, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_24 pan_34, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_02 pan_03, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_42 pan_43, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_30 pan_40, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_34 pan_44, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_03 pan_04, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_43 pan_44, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: pan_04 back_left_1, section: tube, material: al6061, orientation: [0, 1, 0]}
      - {nodes: back_left_1 back_left_2, section: tube, material: al6061, orientation: [0, 1, 0]}
      - {nodes: back_left_2 back_top_left, section: tube, material: al6061, orientation: [0, 1, 0]}
      - {nodes: pan_00 back_right_1, section: tube, material: al6061, orientation: [0, 1, 0]}
      - {nodes: back_right_1 back_right_2, section: tube, material: al6061, orientation: [0, 1, 0]}
      - {nodes: back_right_2 back_top_right, section: tube, material: al6061, orientation: [0, 1, 0]}
      - {nodes: foot_rear_right leg_rear_right_mid, section: tube, material: al6061, orientation: [1, 0, 0]}
      - {nodes: leg_rear_right_mid pan_00, section: tube, material: al6061, orientation: [1, 0, 0]}
      - {nodes: foot_rear_left leg_rear_left_mid, section: tube, material: al6061, orientation: [1, 0, 0]}
      - {nodes: leg_rear_left_mid pan_04, section: tube, material: al6061, orientation: [1, 0, 0]}
      - {nodes: foot_front_right leg_front_right_mid, section: tube, material: al6061, orientation: [1, 0, 0]}
      - {nodes: leg_front_right_mid pan_40, section: tube, material: al6061, orientation: [1, 0, 0]}
      - {nodes: foot_front_left leg_front_left_mid, section: tube, material: al6061, orientation: [1, 0, 0]}
      - {nodes: leg_front_left_mid pan_44, section: tube, material: al6061, orientation: [1, 0, 0]}
      - {nodes: foot_front_right pan_00, section: tube, material: al6061, orientation: [0, 1, 0]}
      - {nodes: foot_front_left pan_04, section: tube, material: al6061, orientation: [0, 1, 0]}
      - {nodes: foot_rear_right pan_04, section: tube, material: al6061, orientation: [1, 0, 0]}
      - {nodes: foot_front_right pan_44, section: tube, material: al6061, orientation: [1, 0, 0]}
      - {nodes: leg_rear_right_mid leg_rear_left_mid, section: tube, material: al6061, orientation: [0, 0, 1]}
      - {nodes: leg_front_right_mid leg_front_left_mid, section: tube, material: al6061, orientation: [0, 0, 1]}
    membranes:
      - {nodes: pan_00 pan_10 pan_11, material: al6061, thickness: 1 mm}
      - {nodes: pan_00 pan_11 pan_01, material: al6061, thickness: 1 mm}
      - {nodes: pan_01 pan_11 pan_12, material: al6061, thickness: 1 mm}
      - {nodes: pan_01 pan_12 pan_02, material: al6061, thickness: 1 mm}
      - {nodes: pan_02 pan_12 pan_13, material: al6061, thickness: 1 mm}
      - {nodes: pan_02 pan_13 pan_03, material: al6061, thickness: 1 mm}
      - {nodes: pan_03 pan_13 pan_14, material: al6061, thickness: 1 mm}
      - {nodes: pan_03 pan_14 pan_04, material: al6061, thickness: 1 mm}
      - {nodes: pan_10 pan_20 pan_21, material: al6061, thickness: 1 mm}
      - {nodes: pan_10 pan_21 pan_11, material: al6061, thickness: 1 mm}
      - {nodes: pan_11 pan_21 pan_22, material: al6061, thickness: 1 mm}
      - {nodes: pan_11 pan_22 pan_12, material: al6061, thickness: 1 mm}
      - {nodes: pan_12 pan_22 pan_23, material: al6061, thickness: 1 mm}
      - {nodes: pan_12 pan_23 pan_13, material: al6061, thickness: 1 mm}
      - {nodes: pan_13 pan_23 pan_24, material: al6061, thickness: 1 mm}
      - {nodes: pan_13 pan_24 pan_14, material: al6061, thickness: 1 mm}
      - {nodes: pan_20 pan_30 pan_31, material: al6061, thickness: 1 mm}
      - {nodes: pan_20 pan_31 pan_21, material: al6061, thickness: 1 mm}
      - {nodes: pan_21 pan_31 pan_32, material: al6061, thickness: 1 mm}
      - {nodes: pan_21 pan_32 pan_22, material: al6061, thickness: 1 mm}
      - {nodes: pan_22 pan_32 pan_33, material: al6061, thickness: 1 mm}
      - {nodes: pan_22 pan_33 pan_23, material: al6061, thickness: 1 mm}
      - {nodes: pan_23 pan_33 pan_34, material: al6061, thickness: 1 mm}
      - {nodes: pan_23 pan_34 pan_24, material: al6061, thickness: 1 mm}
      - {nodes: pan_30 pan_40 pan_41, material: al6061, thickness: 1 mm}
      - {nodes: pan_30 pan_41 pan_31, material: al6061, thickness: 1 mm}
      - {nodes: pan_31 pan_41 pan_42, material: al6061, thickness: 1 mm}
      - {nodes: pan_31 pan_42 pan_32, material: al6061, thickness: 1 mm}
      - {nodes: pan_32 pan_42 pan_43, material: al6061, thickness: 1 mm}
      - {nodes: pan_32 pan_43 pan_33, material: al6061, thickness: 1 mm}
      - {nodes: pan_33 pan_43 pan_44, material: al6061, thickness: 1 mm}
      - {nodes: pan_33 pan_44 pan_34, material: al6061, thickness: 1 mm}
    rigid_links:
      - {master: back_top_left, slave: back_top_right}   # the paper's rigid crossmember
    supports:   # pinned track studs (translations held, rotations free)
      - {node: foot_rear_right, fixed: ux uy uz}
      - {node: foot_rear_left, fixed: ux uy uz}
      - {node: foot_front_right, fixed: ux uy uz}
      - {node: foot_front_left, fixed: ux uy uz}
    pan_nodes: pan_00 pan_01 pan_02 pan_03 pan_04 pan_10 pan_11 pan_12 pan_13 pan_14 pan_20 pan_21 pan_22 pan_23 pan_24 pan_30 pan_31 pan_32 pan_33 pan_34 pan_40 pan_41 pan_42 pan_43 pan_44
    back_left_nodes: pan_04 back_left_1 back_left_2 back_top_left
    back_right_nodes: pan_00 back_right_1 back_right_2 back_top_right
    # The pan plane rides on the pan nodes, the back plane on both side members (defaults).
    anchor_nodes:
      # The paper lets the lap belt attach to the seat: here the lap anchors ride on the rear pan
      # corners; the shoulder belt stays on the sled structure (as in the CAMI set-up, cami-sled).
      A1: pan_04
      A2: pan_00
    output_nodes: pan_22 pan_42 back_top_left back_top_right leg_front_left_mid
    coupling:
      # The paper's economy: a new seat analysis when a load on the seat has changed by 200 N
      # (about a quarter of the occupant's weight), 50 N once a hinge has formed. Assumption:
      # tests/sim/seat_coupling_test.cpp shows these converge to the every-step coupling. Each
      # analysis iterates seat and occupant loads to 0.01 mm (the default coupling.tolerance).
      mode: load_increments
      load_increment: 200 N
      yielded_increment: 50 N
cushions:
  # "lightly padded" (paper): the data.md 5.2 default 75 mm foam in the three-point form,
  # an engineering estimate [D].
  pan:
    force_deflection: {units: [mm, N], points: [[10, 200], [50, 1200], [65, 10000]]}
    friction: 0.5          # assumption: dummy clothing on a fabric cover
  back:
    force_deflection: {units: [mm, N], points: [[10, 200], [50, 1200], [65, 10000]]}
    friction: 0.5
restraint:
  type: lap_diagonal_left  # "lap belt and diagonal shoulder belt" (paper); assumption: over the left shoulder
  anchors:
    # Assumption: lap anchors 0.5 m apart, 50 mm behind the seat reference point and 80 mm above
    # the pan, near the H-point height (86 mm above the pan, data.md 1.4 [V2]).
    A1: [-0.05 m, 0.25 m, 0.08 m]
    A2: [-0.05 m, -0.25 m, 0.08 m]
    # Assumption: shoulder belt anchor behind and above the left shoulder.
    A3: [-0.20 m, 0.20 m, 0.70 m]
  webbing:
    # data.md 5.1 [R]/[D]: polyester, about 8 % elongation at 11.1 kN.
    force_strain: {units: ['%', N], points: [[2, 2780], [4, 5560], [8, 11120]]}
    friction: 0.3          # assumption: webbing on the dummy's clothing
  slack: 0 m               # assumption: belts snug, as in a sled test set-up
