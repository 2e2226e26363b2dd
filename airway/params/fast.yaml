# Constants of the closed-form surrogate (airway/fast.py). Each is read off the
# Drake attempt, not the dissertation: the study `airway-attempt` re-measures the
# branch window in trucorp_normal and reports the surrogate's agreement.
window_low_cm: 0.1        # the branch must leave >= 0.1 cm below the epiglottis hinge
window_high_cm: 0.1       # and >= 0.1 cm above the arytenoid top (it descends as it crosses)
path_shortening_cm: 0.85  # the primary cuts the corner: its branch point lies this much deeper
                          # than the nominal arc along the ITG reference path
ramp_angle_deg: 20.0      # tongue ramp of airway/plant.py
growth_speed_cm_per_s: 17.0   # pump-limited speed seen in the Drake attempts (40 cm3/s)
floor_clearance_cm: 0.4   # oral half-channel 1.1 cm less the primary's 0.7 cm radius
corner_stall_turn_deg: 92.0   # Drake: design 1 stalls at the turn of every locked-neck cadaver
corner_collapsed_below: 0.5   # (turns of 97-103 deg) and passes it at 85 deg; see airway/fast.py
