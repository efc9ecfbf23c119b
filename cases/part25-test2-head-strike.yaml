# 14 CFR 25.562(b)(2), test 2, row-to-row: a transport-category passenger seat with a seat back
# ahead at a typical economy pitch, so the head strikes it and the HIC comes from the strike
# (25.562(c)(5): HIC <= 1,000 where head contact with seats can occur, computed over the head
# contact, criteria.md 1.2 / 4.3). Crash conditions: forward velocity change of at least
# 44 ft/s, at least 16 g within 0.09 s, yawed 10 deg, wings level (criteria.md 5.1 [V]); the
# ideal triangle of the built-in test. Values the regulation does not give are marked
# "assumption" with their reasoning. Not modelled: the floor-rail misalignment preload (the
# seat is rigid) and the seat ahead's own motion (its back is taken rigid in the cabin, with
# padding; a real seat back breaks over).
name: part25-test2-head-strike
description: >-
  14 CFR 25.562 test 2 row-to-row: Hybrid II 50th, rigid seat, lap belt, padded seat back
  ahead at 31 in pitch, ideal 16 g / 44 ft/s triangle, 10 deg yaw to the right.
simulation:
  # The head strike is over by about 0.17 s (it starts at 0.12 s). The run stops at 0.18 s: later,
  # in the rebound, it ends with a step underflow at 0.21 s (head angular acceleration 1500
  # rad/s^2; not diagnosed). Before the one-sided plane fix a foot rising into the seat-back plane
  # from below its edge made it unstable at 0.19 s. Nothing after 0.18 s bears on the strike.
  duration: 0.18 s
  output_interval: 0.5 ms
  # Dormand-Prince as cami-sled (Adams-Moulton stops with a step underflow when the shoulder
  # belt slides, README "Known limits").
  integrator: dormand_prince
crash:
  standard: 14cfr25.562-test2
  # The regulation takes the worse yaw side (25.562(b)(2)). With a symmetric lap belt and a
  # centred seat back ahead the two sides are mirror images; right is taken (reasoning).
  standard_yaw: right
occupant:
  # 25.562(b): "170-pound anthropomorphic test dummy, as defined by 49 CFR Part 572, Subpart B"
  # (criteria.md 5 [V]).
  type: hybrid2_50th
  position:
    # Assumption, as cami-sled: upright seated posture against a back reclined 10 deg; arms along
    # the torso, forearms on the thighs, lower legs vertical ("seated in the normal upright
    # position", 25.562(b)).
    pelvis_pitch: -10 deg
    chest_pitch: -10 deg
    head_pitch: 0 deg
    upper_arm_pitch: -10 deg
    forearm_pitch: 10 deg
    thigh_pitch: 0 deg
    leg_pitch: 0 deg
  settle_time: 0.2 s
seat:
  type: rigid              # the only seat model built; a certification seat deforms (not modelled)
  reference_point: [0, 0, 0]
  pan_angle: 0 deg         # assumption: flat pan, as cami-sled
  back_angle: 10 deg       # assumption: a typical aircraft seat-back recline (10-15 deg)
  floor_height: 0.43 m     # assumption: pan 0.43 m (17 in) above the floor puts the heels on it
cushions:
  # Assumption: the data.md 5.2 default 75 mm foam in the three-point form, an engineering
  # estimate [D], as cami-sled.
  pan:
    force_deflection: {units: [mm, N], points: [[10, 200], [50, 1200], [65, 10000]]}
    friction: 0.5          # assumption: dummy clothing on a fabric cover
  back:
    force_deflection: {units: [mm, N], points: [[10, 200], [50, 1200], [65, 10000]]}
    friction: 0.5
restraint:
  # Assumption: a lap belt only, the usual restraint of a transport-category passenger seat
  # and the one with which the torso pivots forward about the belt and the head strikes the
  # seat back ahead.
  type: lap
  anchors:
    # Assumption, as cami-sled: lap anchors 0.5 m apart, 50 mm behind the seat reference point
    # and 80 mm above the pan, near the H-point height (86 mm above the pan, data.md 1.4 [V2]).
    A1: [-0.05 m, 0.25 m, 0.08 m]
    A2: [-0.05 m, -0.25 m, 0.08 m]
  webbing:
    # data.md 5.1 [R]/[D]: polyester, about 8 % elongation at 11.1 kN.
    force_strain: {units: ['%', N], points: [[2, 2780], [4, 5560], [8, 11120]]}
    friction: 0.3          # assumption: webbing on the dummy's clothing
  slack: 0 m               # assumption: belts snug, as in a sled test set-up
cabin:
  planes:
    # The rear face of the seat back ahead. Geometry (assumptions): pitch 31 in (0.787 m), the
    # middle of the 30-32 in of economy rows; the seat ahead is this seat moved forward by the
    # pitch (its reference point 0.787 m ahead, its back reclined 10 deg, 0.8 m high); its back
    # is 80 mm thick (cushion plus shell), so at height z above the pan the rear face is at
    # x = 0.787 - z tan 10 deg - 0.08 m. The plane covers z = 0.2 ... 0.8 m (centre 0.5 m:
    # x = 0.787 - 0.088 - 0.08 = 0.619 m) and the 0.45 m width of a seat.
    - name: seat_back_ahead
      point: [0.619 m, 0, 0.5 m]
      normal: [-0.985, 0, -0.174]   # (-cos 10 deg, 0, -sin 10 deg): faces aft, toward the occupant
      u_axis: [0, 1, 0]
      size: {u: 0.45 m, v: 0.6 m}
      # Assumption: the padding and the seat back's give (its break-over, not modelled as a
      # mechanism) lumped into one element in the three-point form of the paper's Fig. 4. Sized
      # from the AC 20-146 App. 1 row-to-bulkhead strike (criteria.md 1.2 [V]: mean 61 g over
      # 24 ms): a 4.5 kg head stopped from about 10 m/s at 61 g needs about v^2 / (2 a) = 85 mm
      # at about 61 g x 4.5 kg = 2.7 kN; hence soft to 20 mm, 3 kN at 80 mm, bottoming at
      # 100 mm. An engineering estimate, no measured seat-back curve was available. Note: its
      # mean force to 80 mm is only 1.6 kN and its capacity to 100 mm 310 J, while the head
      # arrives at about 10.6 m/s with 243 J of its own and the torso pushes through the neck
      # (about 355 J absorbed): it bottoms, and HIC is far above 1000. That is what a rigid
      # padded back of this kind does; a real seat back breaks over (not modelled).
      # docs/validation.md, test HeadStrikeEnergy.
      force_deflection: {units: [mm, N], points: [[20, 1000], [80, 3000], [100, 15000]]}
      friction: 0.3        # assumption: dummy head skin on seat-back fabric
injury:
  rule: 14cfr25.562         # the regulation this test is run for: pass/fail in the summary and report
