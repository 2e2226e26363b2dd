# Fig. 3.1 (B-D) for the SRM robot of vine-sim, as a Scenario: the robot lies
# along a wall with the SRM at its tip, turns into an opening in the wall with
# the SRM's hinge, grows through it and on until it presses on a target
# object beyond the wall. The target is the last obstacle. The opening is
# wide enough for the SRM's rigid 15 cm distal part to swing through it; the
# second turn of Fig. 3.1C is left out: once the SRM moved on, nothing in this
# planar model would hold the first corner.
base_x_cm: 0.0
base_y_cm: 0.0
base_heading_deg: 0.0
initial_path:
  name: along_the_wall
  sections:
    - {length_cm: 56.0}
srm_position_cm: 56.0
obstacles:
  - {kind: box, x_cm: 17.5, y_cm: 7.5, size_cm: [25.0, 2.0]}    # wall before the opening
  - {kind: box, x_cm: 75.0, y_cm: 7.5, size_cm: [30.0, 2.0]}    # wall after it
  - {kind: peg, x_cm: 40.0, y_cm: 30.75, radius_cm: 5.0}        # target, beyond the wall
commands:
  - {duration_s: 1.5, pressure_kpa: 0.30, reel: lock, hinge_deg: 90.0}    # B: turn into the opening
  - {duration_s: 4.0, pressure_kpa: 0.42, reel: out, hinge_deg: 90.0}     # C-D: grow to the target
