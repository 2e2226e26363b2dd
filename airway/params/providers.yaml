# Provider skill as placement variability and handling time, and the airway
# condition (Sec. 5.2.6: clean, or soiled with 300 cc of vomit simulant and a
# C-collar). None of these numbers is in the dissertation; they are chosen [U]
# and meant to be swept (issue: airway-sweep).
providers:
  expert:                          # anesthesiologist
    depth_sd_cm: 0.3               # design 1: mouthpiece seating along the oral axis
    angle_sd_deg: 4.0              # design 1: mouthpiece pitch
    seat_sd_cm: 0.3                # design 2: introducer seating on the PPW
    push_fraction: 1.0             # design 2: share of the push limit reached
    handling_s: {median: 3.0, log_sd: 0.3}        # mouthpiece / introducer placement
    assembly_s: {median: 4.0, log_sd: 0.3}        # design 2: advance into the vallecula
  novice:                          # paramedic after brief training
    depth_sd_cm: 0.6
    angle_sd_deg: 9.0
    seat_sd_cm: 0.6
    push_fraction: 0.85
    handling_s: {median: 5.0, log_sd: 0.4}
    assembly_s: {median: 7.0, log_sd: 0.4}
conditions:
  clean:
    friction_factor: 1.0
    neck_mobility_factor: 1.0
    extra_time_s: 0.0
  soiled:                          # particulate simulant raises friction [U]; the C-collar locks the neck
    friction_factor: 1.4
    neck_mobility_factor: 0.3
    extra_time_s: 8.0              # suction and clearing the view [U]
