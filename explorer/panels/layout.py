"""Widths of the docked panels (px) at 1400×900 and up (one place)."""

CONTROL_WIDTH = 430  # the docked control panel
PLOT_WIDTH = 950  # the docked plot panel (the rest of a 1400 px window)
PLOT_WIDTH_WITH_SCENE = 560  # when the SWIFT 3-D scene needs the canvas
