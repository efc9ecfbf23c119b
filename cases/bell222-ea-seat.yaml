# The paper's energy-absorbing helicopter crew seat test (Laananen, Results): a prototype
# lightweight crew seat for the Bell 222, tested at CAMI, vertical energy absorption by crushing of
# a honeycomb cylinder in the seat's height-adjustment posts. The most severe test: 9.1 m/s, an
# approximately trapezoidal 20 g pulse with the impact vector 60 deg below the longitudinal axis;
# 50th-percentile dummy, lap belt and diagonal shoulder belt; the paper reports SI at 0.15 s.
# The paper gives no seat geometry, crush load or stroke, and its Fig. 8 (the pulse) is not in the
# text: those values come from published crew-seat requirements (data.md 5.3) or are assumptions,
# each with its reason below. The seat frame is taken rigid (the paper describes welded aluminium
# tubing on two L-shaped legs; its dimensions are not published): the stroking seat (pan, back
# and the belts anchored to it) moves on the posts against the absorber.
name: bell222-ea-seat
description: >-
  Bell 222 energy-absorbing crew seat test of the paper: 50th dummy, lap + diagonal belt,
  9.1 m/s, trapezoidal 20 g pulse 60 deg below the longitudinal axis, vertical honeycomb absorber.
simulation:
  duration: 0.15 s         # the paper reports SI at 0.15 s
  output_interval: 0.5 ms
  integrator: adams_moulton    # the paper's, as cami-sled (docs/validation.md "Numerical convergence")
crash:
  pulse:
    shape: trapezoid       # "approximately trapezoidal" (paper)
    peak: 20 g             # paper
    velocity_change: 9.1 m/s   # paper: impact velocity 9.1 m/s, the sled brought to rest
    # Assumption: 25 ms onset and offset (Fig. 8 is not in the text); the plateau then follows
    # from 20 g and 9.1 m/s (total 71 ms), a pulse of the 25.562-test class.
    rise_time: 25 ms
    fall_time: 25 ms
    direction: {azimuth: 0 deg, elevation: -60 deg}   # "60 deg below the longitudinal axis" (paper)
occupant:
  type: hybrid2_50th       # "50th percentile dummy" (paper)
  position:
    # Assumption: the cami-sled posture (upright, against a back reclined 10 deg).
    pelvis_pitch: -10 deg
    chest_pitch: -10 deg
    head_pitch: 0 deg
    upper_arm_pitch: -10 deg
    forearm_pitch: 10 deg
    thigh_pitch: 0 deg
    leg_pitch: 0 deg
  settle_time: 0.2 s
seat:
  type: rigid              # frame dimensions not published: taken rigid (see above)
  reference_point: [0, 0, 0]
  pan_angle: 0 deg         # assumption, as cami-sled
  back_angle: 10 deg       # assumption, as cami-sled
  floor_height: 0.43 m     # assumption, as cami-sled
  energy_absorber:
    type: compression      # a crushing honeycomb cylinder (paper)
    # data.md 5.3 [D]: stroking load n g m_eff with MIL-S-58095A's limit-load factor of about
    # 14.5 g, m_eff = 0.8 x 77.1 kg occupant (the part above the seat) + 10 kg stroking seat:
    # 14.5 x 9.81 x 71.7 kg = 10.2 kN. Honeycomb crushes at a nearly constant load: no table.
    operating_load: 10.2 kN
    # data.md 5.3 [R]: MIL-S-58095A crew seats have at least 12 in (305 mm) of vertical stroke.
    stroke_limit: 305 mm
    direction: [0, 0, -1]  # vertical posts: the seat strokes straight down in aircraft axes
    stroking_mass: 10 kg   # data.md 5.3 [D]: stroking seat (bucket, pan, back) mass
    # A crew seat carries its belts on the bucket, so they stroke with it (assumption).
    anchors: A1 A2 A3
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
injury:
  si_until: 0.15 s         # the paper's Severity Index at 0.15 s
