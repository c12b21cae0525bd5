"""The shared base every part may import, and which imports no other part:
value types that cross parts (``PlannerOutput``, ``Command``, the vehicle
model of eq. 1), settings loading, errors, paths and the numerics
fingerprint."""
