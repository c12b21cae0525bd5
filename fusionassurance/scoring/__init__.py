"""Scoring: CARLA Leaderboard 1.0's criteria and statistics, nuPlan-style
metrics, the route monitor, event success, the FCD contact audit and the
route record's format. Reads the world's ground truth; knows no agent."""
