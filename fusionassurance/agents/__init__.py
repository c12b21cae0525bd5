"""Agents: named compositions of perception, planning and control, looked up
in one registry (``agents.registry``)."""
