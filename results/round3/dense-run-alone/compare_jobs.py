# Job files of a run made alone against the committed five-run batch: every
# evaluation and comparison field equal but the cost fields.
import json, glob, os, sys
new_dir, ref_dir = sys.argv[1], sys.argv[2]
runs = sys.argv[3].split(',')
cost = {'mean_query_seconds', 'collision_checks', 'distance_queries'}
def strip(x):
    if isinstance(x, dict): return {k: strip(v) for k, v in x.items() if k not in cost}
    if isinstance(x, list): return [strip(v) for v in x]
    return x
same = diff = records = 0
for f in sorted(glob.glob(new_dir + '/*.json')):
    name = os.path.basename(f)
    if not any('-run%s-' % r in name for r in runs): continue
    a = json.load(open(f)); b = json.load(open(os.path.join(ref_dir, name)))
    for key in ('evaluation', 'comparison', 'original'):
        if key not in a: continue
        records += 1
        if strip(a[key]) == strip(b.get(key)): same += 1
        else:
            diff += 1; print('differs:', name, key)
    for key in ('contractions',):
        if key in a and a[key] != b.get(key): print('differs:', name, key, a[key], b.get(key)); diff += 1
print('jobs of runs %s: %d records equal, %d differ' % (sys.argv[3], same, diff))
