#!/usr/bin/env python3
# tests/gpu/warpModel.py [JITTER]: a model, not a test, of a GPU warp running the rates loop (solver/Rates.H) in the
# bulk of a 3D lattice jittered by JITTER dp (default 0.1), h/dp 1.3, cells of h, chunk 32: the pair iterations a warp
# runs in the cell loop's chunked mask loop (per row chunk, as many as its busiest lane needs) and from a
# neighbour list (as many as its longest list), against the pairs its lanes need (NOTES: the neighbour list).
import numpy as np, sys
rng=np.random.default_rng(1)
dp=1.0; h=1.3*dp; sup=2*h; jit=float(sys.argv[1]) if len(sys.argv)>1 else 0.1
nx,ny,nz=48,40,36
g=np.stack(np.meshgrid(np.arange(nx),np.arange(ny),np.arange(nz),indexing='ij'),-1).reshape(-1,3)*dp+dp/2
x=g+rng.uniform(-jit,jit,g.shape)*dp
cs=h*(1+1e-6); reach=2
lo=x.min(0)-1e-9; n=np.floor((x.max(0)-lo)/cs).astype(int)+1
c=np.floor((x-lo)/cs).astype(int)
lin=c[:,0]+n[0]*(c[:,1]+n[1]*c[:,2])
order=np.argsort(lin,kind='stable'); x=x[order]; c=c[order]; lin=lin[order]
cnt=np.bincount(lin,minlength=n.prod()); start=np.concatenate([[0],np.cumsum(cnt)])
N=len(x); chunk=32
# interior particles only (a warp in the bulk)
pairsNeeded=0; iters=0; tests=0; listIters=0; warps=0
rows=[(dz,dy) for dz in range(-reach,reach+1) for dy in range(-reach,reach+1)]
for w0 in range(0,N-32,32*7):
    lanes=range(w0,w0+32)
    if any((c[i]<3).any() or (c[i]>n-4).any() for i in lanes): continue
    warps+=1
    counts=[]
    for i in lanes: counts.append(0)
    for (dz,dy) in rows:
        pops=[];lens=[]
        for k,i in enumerate(lanes):
            cy=c[i,1]+dy; cz=c[i,2]+dz; x0=c[i,0]-reach; x1=c[i,0]+reach
            f=x0+n[0]*(cy+n[1]*cz); b=start[f]; e=start[f+(x1-x0)+1]
            d=x[b:e]-x[i]; r2=(d*d).sum(1); hit=(r2<sup*sup); 
            if b<=i<e: hit[i-b]=False
            pops.append(hit.sum()); lens.append(e-b); counts[k]+=hit.sum()
        pairsNeeded+=sum(pops); iters+=max(pops); tests+=max(lens)
    listIters+=max(counts)
print("jitter %.2f dp, warps %d: pairs/lane %.1f, candidates/lane (warp max) %.1f" % (jit,warps,pairsNeeded/warps/32,tests/warps))
print("chunked mask loop: pair iterations/warp %.1f, lane efficiency %.2f" % (iters/warps, pairsNeeded/(32*iters)))
print("neighbour list:   pair iterations/warp %.1f, lane efficiency %.2f" % (listIters/warps, pairsNeeded/(32*listIters)))
