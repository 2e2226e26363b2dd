"""Unit factors: multiply a value in the named unit to get SI, divide to go back."""

KPA = 1.0e3  # Pa
MPA = 1.0e6  # Pa
CM = 1.0e-2  # m
MM = 1.0e-3  # m
UM = 1.0e-6  # m
GRAM = 1.0e-3  # kg
STANDARD_GRAVITY = 9.80665  # m/s^2
