# A sparse roadmap against the quotient of its original under the contraction's
# partition (are its edges exactly those?), and the share of its edges that only
# the longest 5 % of original edges induce. Usage (h5py):
#   quotient_edges.py ORIGINAL.h5:SPARSE.h5 ...
import sys, collections, h5py, numpy as np
def stats(orig, sparse):
    o = h5py.File(orig); s = h5py.File(sparse)
    E0 = o['edges'][:]; V0 = o['states'].shape[0]; w0 = o['weights'][:]
    E = s['edges'][:]; V = s['states'].shape[0]
    off = s['provenance/offsets'][:]; anc = s['provenance/ancestors'][:]
    cluster = np.full(V0, -1)
    for i in range(V): cluster[anc[off[i]:off[i + 1]]] = i
    cu = cluster[E0[:, 0]]; cv = cluster[E0[:, 1]]; m = (cu != cv) & (cu >= 0) & (cv >= 0)
    a = np.minimum(cu, cv)[m]; b = np.maximum(cu, cv)[m]; wl = w0[m]
    shortest = collections.defaultdict(lambda: np.inf)
    for x, y, l in zip(a, b, wl): shortest[(x, y)] = min(shortest[(x, y)], l)
    same = set(shortest) == set(map(tuple, E))
    sl = np.array(list(shortest.values()))
    p95 = np.percentile(w0, 95); p50 = np.percentile(w0, 50)
    print(f"{orig}: original deg {2*len(E0)/V0:.1f}, edge length p95/p50 {p95/p50:.2f}, longest/p50 {w0.max()/p50:.1f}; "
          f"sparse V {100*V/V0:.1f} % E {100*len(E)/len(E0):.1f} % deg {2*len(E)/V:.1f}; sparse edges = quotient: {same}; "
          f"induced only by the longest 5 % of original edges: {100*(sl > p95).mean():.1f} %")
for pair in sys.argv[1:]:
    stats(*pair.split(':'))
