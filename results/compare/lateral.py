# README "The planner network", path head: how far from the route's centre each comparison run drives while moving.
#   .venv/bin/python results/compare/lateral.py   (needs the traces, which git does not keep: drive the 12 routes
#   into results/compare/<name> first with the commands README gives)
import glob, sys, numpy as np, pyarrow.parquet as pq
for d in sys.argv[1:] or ['results/compare/nospeed', 'results/compare/path', 'results/compare/histogram']:
    files = sorted(glob.glob(d + '/traces/*.parquet'))
    if not files:
        print(d, 'no traces'); continue
    lat = []
    for f in files:
        t = pq.read_table(f, columns=['lateral_m', 'vx']).to_pandas()
        lat.append(np.abs(t.lateral_m[t.vx > 1].values))
    a = np.concatenate(lat)
    print('%s: %d traces, median |lateral| %.2f m while moving, beyond 3 m %.0f%% of that time'
          % (d, len(files), np.median(a), 100 * (a > 3).mean()))
