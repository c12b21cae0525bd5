"""The expert's settings (``ExpertConfig``): its speeds, margins and
horizons, and the rules it follows only on a network a user brings
(``user_net_*``; the towns keep world revision 3's expert). Every field
added after records were made is listed, at its default, in
``running.episode.LATER_DEFAULTS``, so that a resume keeps those records."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class ExpertConfig:
    cruise_mps: float = 10.0
    """top speed on open road [m/s] (also capped by the lane limit)"""
    lat_accel_mps2: float = 1.5
    """comfortable lateral acceleration in curves [m/s^2]"""
    decel_mps2: float = 3.0
    """comfortable planning deceleration [m/s^2]"""
    accel_max_mps2: float = 2.0
    speed_gain: float = 1.2
    """accel = gain * (v_des - v) [1/s]"""
    lookahead_min_m: float = 4.0
    lookahead_gain_s: float = 0.6
    """pure-pursuit lookahead = max(min, gain * v) [m]"""
    corridor_margin_m: float = 0.4
    """extra half-width of the driving corridor [m]"""
    standing_margin_m: float = 0.15
    """half-width margin for actors standing still (a walker at the kerb) [m]"""
    follow_gap_m: float = 4.0
    """standstill gap to a leader [m]"""
    time_gap_s: float = 1.2
    stop_margin_m: float = 1.0
    """stop this far before a stop line [m]"""
    stop_hold_s: float = 1.0
    """stand still this long at a stop sign [s]"""
    yield_eta_s: float = 5.0
    """on a minor link, wait for foes arriving within this time [s]"""
    predict_s: tuple[float, ...] = (0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0)
    """times at which walkers and crossing vehicles are extrapolated [s]"""
    horizon_m: float = 50.0
    deadlock_wait_s: float = 6.0
    """standing this long inside a junction behind a standing actor: edge past it [s]"""
    overtake_wait_s: float = 3.0
    """a vehicle standing in our lane this long (away from signals) is passed [s]"""
    overtake_free_m: float = 40.0
    """our lane beyond the blocker must be empty this far (it is not a queue) [m]"""
    overtake_clear_m: float = 80.0
    """the opposite lane must be free of oncoming traffic this far [m]"""
    evade_offset_m: float = 1.0
    """move this far right for a vehicle coming at us in our lane [m]"""
    user_net_limit_share: float = 0.9
    """on a network a user brings (a route with no town): the free speed is this share of the lane's limit, as
    SUMO's drivers keep to about the limit, at most the speed it can stop from within ``horizon_m`` at
    ``decel_mps2`` and never below the towns' rule; on the towns ``cruise_mps`` caps it (the expert of world
    revision 3, whose records hold); 0: the towns' rule everywhere"""
    user_net_nudge_past_walkers: bool = False
    """on a network a user brings, edge past a walker standing in its path in a junction as past a vehicle
    (``deadlock_wait_s``); False (default): wait for it, as a walker waiting for the ego gives up after
    ``YieldSettings.walker_remove_s`` (edging past one, pure pursuit cuts the corner into it); the towns edge
    past (world revision 3's expert)"""
    user_net_nudge_past_merging: bool = True
    """on a network a user brings, a standing 'leader' on another lane inside the junction (its way merges into
    ours) is edged past as a standing obstacle (``deadlock_wait_s``): SUMO's driver there waits for the ego as
    its own leader, and each would wait for ever (bs_tls_rand005); False: it stays a leader"""
    user_net_link_foes: bool = True
    """on a network a user brings, give way on a minor link only to the vehicles SUMO's junction logic says it
    must: one inside the junction on a link that crosses or merges with ours (the ``<request>`` foes bit), one
    approaching on a lane whose links ours must wait for (the response bit); False: to any vehicle inside the
    junction or approaching it (the towns' rule: on OSM's joined junctions there nearly always is one)"""
    user_net_steer_lat_accel_mps2: float = 3.0
    """on a network a user brings, at most the speed at which this step's steering (pure pursuit's curvature)
    keeps the lateral acceleration within this [m/s^2], and at least ``user_net_steer_min_mps``: in a tight
    junction turn, or steering back to a path it swung wide of, the expert slows as a driver does instead of
    keeping the speed of what lies ahead (osm_city_s2_rand006 swung 5 m wide of a hairpin at 4.5 m/s and drove
    on in the oncoming lane); 0: no such cap (the towns' rule)"""
    user_net_steer_min_mps: float = 2.0
    user_net_curve_brake: bool = True
    """on a network a user brings, brake for a curve ahead with the deceleration that reaches its speed there,
    once that deceleration is ``user_net_curve_brake_min_mps2`` or more (the speed law's lag alone reached a
    sharp junction turn at twice its speed and swung wide of it, osm_city_s2_rand007); False: the speed law
    only (the towns' rule)"""
    user_net_curve_brake_min_mps2: float = 1.5
    """below this, the speed law alone: braking gently from far off for every curve cost a third of the pace
    on bs [m/s^2]"""
    user_net_own_arc: bool = True
    """on a network a user brings, also sweep the way pure pursuit drives from where the ego stands (a
    kinematic rollout, ``user_net_arc_s`` at its speed, at least 4 m) for standing vehicles: where it meets one,
    a shorter lookahead (tighter to the path) whose way is clear replaces it, else the expert stops short. The route's sweep alone misses a car the ego swings into off its path
    (osm_city_s2_rand007 cut into a car standing in the oncoming lane and stayed wedged); False: the route's
    sweep only (the towns' rule)"""
    user_net_ignore_followers: bool = True
    """on a network a user brings, never give way to a vehicle behind the ego's rear coming its way (within 90
    degrees of its heading) that the prediction puts in its path ahead (turning, a follower's straight-line
    extrapolation crosses the ego's path): it is the follower's to brake; the expert braking for it was
    rear-ended (bs_rand004) and wedged; False: the towns' rule"""
    user_net_arc_s: float = 1.5
    """how far ahead that way is swept, in time at the ego's speed [s]"""
