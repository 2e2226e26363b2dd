"""Airway anatomy, tissue proxy, intubation devices and attempts (Haggerty 2023, Ch. 5)."""
