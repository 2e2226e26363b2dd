# The operating sequence of Fig. 3.2 for the SRM robot of vine-sim, as a
# Scenario: grow at low pressure with the SRM holding, lock the reel and raise
# the pressure so the everting body pulls the SRM to the tip, bend the hinge,
# grow on past a peg, and retract by reeling in at low pressure.
base_x_cm: 0.0
base_y_cm: 0.0
base_heading_deg: 0.0
initial_path:
  name: start
  sections:
    - {length_cm: 30.0}
srm_position_cm: 30.0
obstacles:
  - {kind: peg, x_cm: 55.0, y_cm: -9.0, radius_cm: 2.5}
commands:
  - {duration_s: 5.0, pressure_kpa: 0.42, reel: out}               # D-E: grow, SRM holds
  - {duration_s: 3.0, pressure_kpa: 0.80, reel: lock}              # F: SRM pulled to the tip
  - {duration_s: 1.5, pressure_kpa: 0.30, reel: lock, hinge_deg: 60.0}   # G: bend
  - {duration_s: 5.0, pressure_kpa: 0.42, reel: out, hinge_deg: 60.0}    # G: grow past the peg
  - {duration_s: 4.0, pressure_kpa: 0.30, reel: in}                # J: retract
