"""A project: the scenario file, bid terms, the estimate and its text, calibration."""
