"""Reports from records and traces: summary tables, figures (plain SVG),
the HTML report, replays and the trace analyses (``runner.py analyse``).
Reads records; drives nothing."""
