"""The world: SUMO session, networks, traffic, the ego plant and its
moveToXY coupling, and the ground-truth observation. Only this package
talks to libsumo."""
