# README "The paper's tables": how long each network row stands while its planner sees no reason to.
#   .venv/bin/python results/paper/standstill.py [folder] [--seed K]   (default results/paper, every seed; needs the
#   traces, which git does not keep: they are written by runner.py paper into <folder>/traces/; --seed K: only the
#   runs of paper seed K, whose traffic seeds are route index + 1000 (K - 1))
# Standing: speed below 0.1 m/s. "For nothing": the planner's red-light and stop-sign probabilities are below 0.5
# and its BEV holds no object, yet the speed its waypoints imply (planned_speed_mps, 2nd waypoint gap / 0.5 s)
# is below 0.4 m/s: PID (the waypoints' spacing), InterFuser's controller (the distance it may drive along them)
# and the MPC (their speeds, safety_controller's v_plan) all take their speed from the waypoints and stay put.
# A row's traces may be fewer than its records (records adopted without their traces).
import glob, sys, collections, pyarrow.parquet as pq

args = sys.argv[1:]
seed = None
if '--seed' in args:
    i = args.index('--seed')
    seed = int(args[i + 1])
    del args[i:i + 2]
folder = args[0] if args else 'results/paper'
cols = ['t', 'vx', 'dbg_p_red_light', 'dbg_p_stop_sign', 'dbg_objects', 'dbg_planned_speed_mps']
rows = collections.defaultdict(lambda: [0, 0.0, 0.0, 0.0, 0.0, 0.0])  # traces, sim s, standing, nothing, slow, no sign
for f in sorted(glob.glob(folder + '/traces/*.parquet')):
    name = f.rsplit('/', 1)[1]
    agent = name.split('__')[1]
    if seed is not None and (int(name.rsplit('__s', 1)[1].split('.')[0]) - 1) // 1000 != seed - 1:
        continue
    try:
        t = pq.read_table(f, columns=cols).to_pandas()
    except Exception:  # not a network row: its traces carry no planner columns
        continue
    dt = t.t.diff().fillna(t.t.iloc[0]) if len(t) else t.t
    standing = t.vx.abs() < 0.1
    slow = t.dbg_planned_speed_mps < 0.4
    no_sign = standing & slow & (t.dbg_p_red_light < 0.5) & (t.dbg_p_stop_sign < 0.5)
    nothing = no_sign & (t.dbg_objects == 0)
    r = rows[agent]
    r[0] += 1; r[1] += dt.sum(); r[2] += dt[standing].sum(); r[3] += dt[nothing].sum(); r[4] += dt[standing & slow].sum()
    r[5] += dt[no_sign].sum()
print('| row | traces | sim time (s) | standing | standing, waypoints < 0.4 m/s | the same, no red light or stop sign |'
      ' standing for nothing (no object either) |')
print('| --- | --- | --- | --- | --- | --- | --- |')
for agent, (n, sim, st, nothing, slow, no_sign) in sorted(rows.items()):
    print(f'| {agent} | {n} | {sim:.0f} | {100 * st / sim:.0f} % | {100 * slow / sim:.0f} % | {100 * no_sign / sim:.0f} % '
          f'| {100 * nothing / sim:.0f} % |')
