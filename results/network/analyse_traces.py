# The numbers of README "The planner network" (failure analysis) from results/network records and traces:
#   .venv/bin/python results/network/analyse_traces.py   (needs the traces, which git does not keep: drive the routes first with
#   runner.py evaluate --agent fusionassurance --routes all --out results/network --workers 2 --overwrite)
import json, glob, numpy as np, collections, pyarrow.parquet as pq
recs=[json.load(open(f)) for f in sorted(glob.glob('results/network/records/*fusionassurance*.json'))]
rc=np.array([r['route_completion'] for r in recs])
print('n',len(recs),'RC',rc.mean().round(1),'median',np.median(rc),'RC>=90',(rc>=90).sum())
c=collections.Counter()
for r in recs:
    for i in r['infractions']:
        if i['type'].startswith('collision'):
            d=i['detail']; c[(i['type'], d.get('ego_at_fault'), 'stand' if d.get('ego_speed_mps',1)<0.5 else 'moving')]+=1
        else: c[(i['type'], i['detail'].get('kind',''))]+=1
for k,v in sorted(c.items(), key=str): print(k,v)
# stuck analysis: for blocked/deadlock/timeout, last 30 s planned speed and p_red
for r in recs:
    if r['status'] in ('blocked','deadlock','timeout'):
        t=pq.read_table(f"results/network/traces/{r['route_id']}__fusionassurance__s{r['seed']}.parquet",
            columns=['t','dbg_planned_speed_mps','dbg_p_red_light','dbg_ctrl_obstacles_in_field','lateral_m','dbg_ctrl_front_gap_m'])
        tt=np.array(t['t']); m=tt>tt[-1]-30
        ps=np.array(t['dbg_planned_speed_mps'],dtype=float)[m]; pr=np.array(t['dbg_p_red_light'],dtype=float)[m]
        ob=np.array(t['dbg_ctrl_obstacles_in_field'],dtype=float)[m]; lat=np.array(t['lateral_m'])[m]
        gap=np.array(t['dbg_ctrl_front_gap_m'],dtype=float)[m]
        print(r['route_id'], r['status'], 'RC %.0f'%r['route_completion'], 'plan v med %.2f'%np.nanmedian(ps), 'p_red med %.2f'%np.nanmedian(pr), 'obs in field med %.0f'%np.nanmedian(ob), 'front gap med %.1f'%np.nanmedian(gap), '|lat| %.1f'%np.abs(lat).mean(), 'blocked_by', [b.get('id', b) if isinstance(b, dict) else b for b in r.get('blocked_by', [])][:2])
# how much of the time it moves a completed route's ego is more than 3 m from the route's centre
t = pq.read_table('results/network/traces/town01_02__fusionassurance__s2.parquet', columns=['lateral_m', 'vx'])
lat, v = np.array(t['lateral_m']), np.array(t['vx'])
print('town01_02: |lateral| > 3 m for %.0f%% of the moving time' % (100 * (np.abs(lat[v > 1]) > 3).mean()))
