# README "Where it stands": wall time per simulated second of one row's records, per CPU (numerics.cpu), and for one
# paper seed on its own.
#   .venv/bin/python results/paper/speed.py [folder] [--agent A] [--seed K]
#   (default results/paper, agent histogram-pid; --seed K: only the runs of paper seed K, whose traffic seeds are
#   route index + 1000 (K - 1)). Sums wall_time_s over sim_time_s, so long routes weigh by their length.
import collections, glob, json, re, sys

args = sys.argv[1:]
opts = {}
for flag in ('--agent', '--seed'):
    if flag in args:
        i = args.index(flag)
        opts[flag] = args[i + 1]
        del args[i:i + 2]
folder = args[0] if args else 'results/paper'
agent = opts.get('--agent', 'histogram-pid')
seed = int(opts['--seed']) if '--seed' in opts else None
sums = collections.defaultdict(lambda: [0, 0.0, 0.0])  # runs, wall s, sim s
for path in sorted(glob.glob(f'{folder}/records/*__{agent}__s*.json')):
    traffic_seed = int(re.search(r'__s(\d+)\.json$', path).group(1))
    if seed is not None and traffic_seed // 1000 != seed - 1:
        continue
    rec = json.load(open(path))
    s = sums[str(rec.get('numerics', {}).get('cpu'))]
    s[0] += 1
    s[1] += rec['wall_time_s']
    s[2] += rec['sim_time_s']
print(json.dumps({cpu: {'runs': n, 'wall_s_per_sim_s': round(w / t, 3)} for cpu, (n, w, t) in sums.items()},
                 indent=1))
