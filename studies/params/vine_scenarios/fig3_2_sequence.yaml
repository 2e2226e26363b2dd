# The operating sequence of Fig. 3.2 for the SRM robot of vine-sim, as a
# Scenario: grow at low pressure with the SRM holding (D-E), lock the reel and
# raise the pressure so the everting body pulls the SRM to the tip (F), bend
# the hinge and grow on past a peg (G), and retract by reeling in at low
# pressure (J). The course is short enough for --quick to run it whole: the
# peg sits on the bent heading 23 cm beyond the hinge, 4 cm to the right of
# it, so the growing tip meets it off-centre and slides around it. With the
# robot's 15 cm distal part the hinge is 21 cm from the base after F.
base_x_cm: 0.0
base_y_cm: 0.0
base_heading_deg: 0.0
initial_path:
  name: start
  sections:
    - {length_cm: 30.0}
srm_position_cm: 30.0
obstacles:
  - {kind: peg, x_cm: 39.25, y_cm: -1.0, radius_cm: 2.5}    # met while growing straight
  - {kind: peg, x_cm: 30.1, y_cm: 21.0, radius_cm: 2.5}     # reached after the bend
commands:
  - {duration_s: 2.0, pressure_kpa: 0.42, reel: out}               # D-E: grow, SRM holds
  - {duration_s: 1.5, pressure_kpa: 0.80, reel: lock}              # F: SRM pulled to the tip
  - {duration_s: 1.0, pressure_kpa: 0.30, reel: lock, hinge_deg: 60.0}   # G: bend
  - {duration_s: 3.0, pressure_kpa: 0.42, reel: out, hinge_deg: 60.0}    # G: grow past the peg
  - {duration_s: 3.0, pressure_kpa: 0.30, reel: in}                # J: retract
