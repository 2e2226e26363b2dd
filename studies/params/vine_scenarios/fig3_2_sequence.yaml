# The operating sequence of Fig. 3.2 for the SRM robot of vine-sim, as a
# Scenario: grow at low pressure with the SRM holding until the tip meets a
# peg (D-E), lock the reel and raise the pressure so the everting body pulls
# the SRM to the tip (F), bend the hinge to steer around that peg and grow on
# until the tip reaches a second one (G), and retract by reeling in at low
# pressure (J). The course is short enough for --quick to run it whole (a
# growth speed of about 2.5 cm/s at 0.42 kPa): the first peg stands 3 cm of
# growth ahead of the tip, the second 3 cm of growth along the 60 deg heading
# the bend gives. The hinge lies 15 cm (the SRM's distal part) behind the
# tip, about 18 cm from the base after F; every bend of the body springs
# back straight once the hinge goes passive.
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
  - {duration_s: 2.5, pressure_kpa: 0.42, reel: out, hinge_deg: 60.0}    # G: grow to the next peg
  - {duration_s: 2.0, pressure_kpa: 0.30, reel: in}                # J: retract
