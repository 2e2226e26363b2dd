"""Controllers for the soft robots (Koopman models and Koopman-LQR arrive with Ch. 4)."""
