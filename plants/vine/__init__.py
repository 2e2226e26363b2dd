"""Everting vine robots (Haggerty 2023, Ch. 2-3): closed-form environment models."""
