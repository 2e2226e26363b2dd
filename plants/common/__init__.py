"""Small pieces shared by every plant: unit factors and argument checks."""
