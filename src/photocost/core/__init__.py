"""The model itself: catalogue, validation, equations, error routine, limits, Monte Carlo.

No spreadsheet library here: this is what the xlwings Lite module is built from.
"""
