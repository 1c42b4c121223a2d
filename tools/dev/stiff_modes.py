#!/usr/bin/env python3
# tools/dev/stiff_modes.py — eigenvalues of the Jacobian tools/dev/stiff_modes.c
# writes: the fastest modes' lambda*dt, RK4's amplification |R| against the
# exact exp(lambda*dt), and the states each mode moves most (qd2 = the
# foot's angular rate, qd3 the shank's, ccN the contractile components).
import sys
import numpy as np

lines = sys.stdin.read().split('\n')
n, dt = lines[0].split()
n, dt = int(n), float(dt)
J = np.array([[float(v) for v in lines[1 + j].split()] for j in range(n)]).T
names = lines[1 + n].split()
w, V = np.linalg.eig(J)
for k in np.argsort(-np.abs(w))[:int(sys.argv[1]) if len(sys.argv) > 1 else 4]:
    z = w[k] * dt
    R = abs(1 + z + z * z / 2 + z ** 3 / 6 + z ** 4 / 24)
    comp = np.abs(V[:, k])
    top = np.argsort(-comp)[:4]
    print("lambda*dt %+.3f%+.3fi  |R| %.3f (exact %.3f)  moves %s" % (
        z.real, z.imag, R, abs(np.exp(z)), ", ".join("%s %.2f" % (names[t], comp[t] / comp.max()) for t in top)))
