"""Soft robotic intubation: airway models and success-rate sweeps (Ch. 5, later issues)."""
