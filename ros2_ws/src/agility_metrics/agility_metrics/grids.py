"""Default grids of the envelope charts (kept import-light for the command line)."""

DEFAULT_ALT_FT = tuple(float(a) for a in range(0, 40001, 5000))
DEFAULT_MACH = tuple(round(0.2 + 0.05 * k, 4) for k in range(15))  # 0.2 .. 0.9
