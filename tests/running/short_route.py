"""A short drive on town01 without traffic (route id 'short'), for batch tests that need a real route fast."""

SHORT_ROUTE_TOML = """
id = "short"
town = "town01"
via_edges = ["sw_s", "s_c"]
depart_pos_m = 120.0
density = 0.0
seed = 4
"""
