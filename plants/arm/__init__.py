"""Pneumatic soft continuum arms (Haggerty 2023, Ch. 4): Drake plants, muscles, sensors."""
