"""Rows of the dense repair tables from `rsec evaluate --simplify --json` reports:
scenario, run, bound, compression, raw path and worst, simplified path and worst,
connectivity, answered share.  Usage: python3 table.py REPORT.json ..."""
import json, sys, re
rows = []
for f in sys.argv[1:]:
    j = json.load(open(f))
    for s in j['sparse']:
        c = s['comparison']; sc = s['simplified_comparison']; e = s['evaluation']
        p = s['parameters'] if isinstance(s.get('parameters'), dict) else {}
        T = p.get('repair_stretch', 'none')
        name = f.split('/')[-1]
        m = re.match(r'(\w+?)-(run\d)', name)
        scen, run = (m.group(1), m.group(2)) if m else (name.split('-')[0], 'run0')
        rows.append((scen, run, str(T), c['compression'], c['path_degradation'], c['worst_query_ratio'], sc['path_degradation'], sc['worst_query_ratio'], e['connectivity'], e['answered_share']))
for r in sorted(rows):
    print(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]:.1f} | {100*r[4]:.1f} % | {r[5]:.2f} | {100*r[6]:.1f} % | {r[7]:.2f} | {100*r[8]:.1f} % | {100*r[9]:.1f} % |")
