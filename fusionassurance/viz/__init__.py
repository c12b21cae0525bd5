"""Figures for reports, from records and summaries (plain SVG, no plotting
library needed)."""
