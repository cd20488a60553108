#!/usr/bin/python3
"""The linearised SPH solid operator of Rift's rock, assembled as a matrix, for thin plates (docs/bending.md).

At small strain the rock's right-hand side is linear in the displacement: the velocity gradient with the kernel
gradient correction, L_a = sum_b V_b (v_b - v_a) (x) omega_ab, and the stress divergence
sum_b V_a V_b (sigma_a omega_ab - sigma_b omega_ba).  With the linear correction omega_ab = B_a grad W_ab,
B_a = M_a^-1 (Rift's `-rift_rock_correction full`); a total-Lagrangian scheme with the same kernel and correction
has this same operator (reference and current configuration coincide at small strain), so what this script shows
holds for both.  With `quad` the weights are exact for quadratic fields (moving least squares, p = (e, e e/2) W).

  static  the plate clamped at both ends under its own weight (tutorials/ex9_waterplate, dry): K u = f solved
  modal   the free-free plate (tutorials/ex5_plate -rift_plate_free): the first bending frequency of K, M = rho V
  beam    Timoshenko beam references (a beam finite-element model: shear and rotary inertia)
  clamp   the clamped plate against the plane-strain continuum (bilinear finite elements, scipy's sparse solver:
          python3-scipy): the midspan error split
          into the bending share and the root rotation, with Rift's clamp (fixed particles) and a mirror clamp
  tensile the clamped plate's tensile instability without artificial stress: the load factor at which its weight's
          stress, through the kernel's Hessian, makes the stiffness indefinite, and under a uniform tension
  stability  the free-free plate's linearised dynamics as Rift steps them (the pressure from the kernel-sum continuity
          equation, or from the corrected strain): the highest frequency and the fastest growing mode
  check   asserts the findings of docs/bending.md at t/dp = 3 (seconds): exits 1 if one fails

Usage: bending_operator.py static|modal|beam|clamp|tensile|stability|check [t/dp ...]
"""
import functools
import sys
import numpy as np


def cubic(q):
    """Rift's default kernel (2D cubic spline, support 2h): W and dW/dq for h = 1"""
    s = 10 / (7 * np.pi)
    w = np.where(q < 1, 1 - 1.5 * q**2 + 0.75 * q**3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0)) * s
    dw = np.where(q < 1, -3 * q + 2.25 * q**2, np.where(q < 2, -0.75 * (2 - q) ** 2, 0)) * s
    return w, dw


def cubic_d2(q):
    """its second derivative d2W/dq2 for h = 1"""
    return np.where(q < 1, -3 + 4.5 * q, np.where(q < 2, 1.5 * (2 - q), 0)) * 10 / (7 * np.pi)


def weights(P, dp, h, mode):
    """omega[a, b] (2-vectors) of every pair: 'lin' (B grad W) or 'quad' (second-order MLS)"""
    V = dp * dp
    e = P[None, :, :] - P[:, None, :]  # x_b - x_a
    r = np.linalg.norm(e, axis=2)
    w, dw = cubic(r / h)
    nb = (r < 2 * h) & (r > 0)
    w = np.where(nb, w / h**2, 0)
    gW = np.where(nb[..., None], -e * (dw / h**3 / np.where(r > 0, r, 1))[..., None], 0)  # grad_a W_ab
    if mode == 'raw':  # the uncorrected kernel gradient (Rift's continuity equation)
        return gW
    if mode == 'lin':
        B = np.linalg.inv(np.einsum('abi,abj->aij', e * V, gW))
        return np.einsum('abj,ajk->abk', gW, B)
    p = np.stack([e[..., 0], e[..., 1], 0.5 * e[..., 0] ** 2, e[..., 0] * e[..., 1], 0.5 * e[..., 1] ** 2], -1)
    q = p * w[..., None]
    Ai = np.linalg.pinv(np.einsum('abi,abj->aij', q * V, p), rcond=1e-10)
    return np.einsum('aji,abj->abi', Ai, q)[..., :2]


def stiffness(P, dp, h, mode, E, nu, cols, image=None, pressure='var'):
    """the columns `cols` (dof indices 2a + d) of dF/du, F the particles' internal forces (plane strain): the
    operator of dynamic_operator (symmetric with the default pressure).  image: for the fixed particles (the others -1), the particle whose
    displacement they take with the sign reversed (a mirror clamp); without it a fixed particle stays at u = 0 and
    its stress comes from its neighbours, as in Rift.  pressure: as in dynamic_operator ('raw': Rift's continuity)"""
    N = len(P)
    perm = np.ravel([[a, N + a] for a in range(N)])  # dof 2a + d of the columns here is d N + a there
    K = dynamic_operator(P, dp, h, mode, pressure, E, nu)[np.ix_(perm, perm)]
    if image is not None:  # u = T u', the images' entries overwritten: K T
        img = np.where(image >= 0)[0]
        T = np.eye(2 * N)
        for d in range(2):
            T[2 * img + d, :] = 0
            T[2 * img + d, 2 * image[img] + d] = -1
        K = K @ T
    return K[:, list(cols)]


def plate_lattice(L, t, nt):
    """the free-free plate's particles (ex5 -rift_plate_free): a lattice of spacing t/nt on [0, L] x [0, t]"""
    dp = t / nt
    X, Y = np.meshgrid(np.arange(dp / 2, L, dp), dp * (np.arange(nt) + 0.5))
    return np.c_[X.ravel(), Y.ravel()]


def wEB_freefree(L, t, E, nu, rho):
    """Euler-Bernoulli frequency of the free-free plate's first bending mode (kL = 4.730, plane strain)"""
    return (4.730040745 / L) ** 2 * np.sqrt(E * t**2 / (12 * rho * (1 - nu**2)))


def dynamic_operator(P, dp, h, mode, pressure, E, nu):
    """the 2N x 2N matrix K of F = K u as Rift's time stepping has it: the deviatoric stress from the corrected velocity
    gradient ('lin' or 'quad' weights), the pressure from the continuity equation, whose divergence is the raw kernel
    sum (pressure 'raw', Rift's) or the same corrected one ('var': then K is symmetric), the stress divergence with
    the corrected weights.  Plane strain: sigma = K_b div u I + 2G (eps - tr eps / 3 I)"""
    V, N = dp * dp, len(P)
    Kb, G = E / (3 * (1 - 2 * nu)), E / (2 * (1 + nu))

    def grad_matrices(om):  # u_b - u_a weighted: W_j[a, b] = V om_ab,j, W_j[a, a] = -V sum_b om_ab,j
        Ws = []
        for j in range(2):
            Wj = V * om[:, :, j]
            Wj[np.diag_indices(N)] -= Wj.sum(axis=1)
            Ws.append(Wj)
        return Ws
    A0, A1 = grad_matrices(weights(P, dp, h, mode))
    R0, R1 = grad_matrices(weights(P, dp, h, 'raw')) if pressure == 'raw' else (A0, A1)
    Z = np.zeros((N, N))
    # strains as maps of (u0, u1): [N x 2N] blocks
    e00, e11, e01 = np.hstack([A0, Z]), np.hstack([Z, A1]), 0.5 * np.hstack([A1, A0])
    trq, trr = e00 + e11, np.hstack([R0, R1])
    s00 = Kb * trr + 2 * G * (e00 - trq / 3)
    s11 = Kb * trr + 2 * G * (e11 - trq / 3)
    s01 = 2 * G * e01
    F0 = -V * (A0.T @ s00 + A1.T @ s01)
    F1 = -V * (A0.T @ s01 + A1.T @ s11)
    return np.vstack([F0, F1])


def stability(nt, hf, mode, pressure, L=0.2, t=0.02, E=2e6, nu=0.3975, rho=1000):
    """the free-free plate's linearised dynamics u'' = K u / (rho V): the highest frequency (for the step limit, as
    omega_max h / c) and the fastest growing mode (growth rate over the first bending frequency); stable iff every
    eigenvalue of K / (rho V) is real and not positive"""
    dp, h = t / nt, hf * t / nt
    P = plate_lattice(L, t, nt)
    lam = np.linalg.eigvals(dynamic_operator(P, dp, h, mode, pressure, E, nu) / (rho * dp * dp))
    s = np.sqrt(lam.astype(complex))
    growth = np.abs(s.real).max()  # the roots come in pairs +-s: the larger real part grows
    c = np.sqrt((E / (3 * (1 - 2 * nu)) + 4 * E / (2 * (1 + nu)) / 3) / rho)
    wEB = wEB_freefree(L, t, E, nu, rho)
    return np.abs(s).max() * h / c, growth / wEB, growth * h / c


def kdk_growth(z):
    """e-folds per step of an undamped mode of frequency omega under TSRIFTKDK when its two entries (velocity and
    stress) are both kicked (docs/physics.md §6), z = omega dt: the step is linear in (w, p), p the predicted state at
    which the kept rate F = A p was evaluated: p' = w + dt A p, w' = w + dt/2 A p + dt/2 A p'.  About z^4/4 for small z"""
    A, I = np.array([[0.0, z], [-z, 0.0]]), np.eye(2)
    M = np.block([[I + A / 2, A / 2 + A @ A / 2], [I, A]])  # w' = (I + A/2) w + (A/2 + A^2/2) p, p' = w + A p
    return float(np.log(np.abs(np.linalg.eigvals(M)).max()))


def timoshenko(L, t, E, nu, rho, bc, q=None, ne=400, kappa=5 / 6):
    """Timoshenko beam (plane strain), linear elements with one-point shear: the midspan deflection under the load q
    ('cc') or the first bending frequency ('cf' cantilever, 'ff' free-free)"""
    Ep, G, A, I = E / (1 - nu**2), E / (2 * (1 + nu)), t, t**3 / 12
    n, le = ne + 1, L / ne
    K, M, f = np.zeros((2 * n, 2 * n)), np.zeros((2 * n, 2 * n)), np.zeros(2 * n)
    for k in range(ne):
        i = [2 * k, 2 * k + 1, 2 * k + 2, 2 * k + 3]  # w, theta at both ends
        B = np.array([-1 / le, -0.5, 1 / le, -0.5])
        K[np.ix_(i, i)] += Ep * I / le * np.array([[0, 0, 0, 0], [0, 1, 0, -1], [0, 0, 0, 0], [0, -1, 0, 1]]) + kappa * G * A * le * np.outer(B, B)
        m = rho * le / 6 * np.array([[2, 1], [1, 2]])
        M[np.ix_(i[::2], i[::2])] += m * A
        M[np.ix_(i[1::2], i[1::2])] += m * I
        if q is not None:
            f[i[0]] += q * le / 2
            f[i[2]] += q * le / 2
    fix = {'cc': [0, 1, 2 * n - 2, 2 * n - 1], 'cf': [0, 1], 'ff': []}[bc]
    free = [k for k in range(2 * n) if k not in fix]
    Kf, Mf = K[np.ix_(free, free)], M[np.ix_(free, free)]
    if q is not None:
        u = np.zeros(2 * n)
        u[free] = np.linalg.solve(Kf, f[free])
        return u[2 * (n // 2)]
    Lc = np.linalg.cholesky(Mf)
    Li = np.linalg.inv(Lc)
    ev = np.sort(np.linalg.eigvalsh(Li @ Kf @ Li.T))
    return np.sqrt(ev[2] if bc == 'ff' else ev[0])


def clamp_span(clamp, L, dp):
    """the span the beam theories and the continuum take for a clamp: L between the faces where the lattices meet,
    L + dp between the held columns of the mirror clamp (Rift's -rift_rock_clamp_mirror), and the offset of the
    span's first particle column from its end"""
    return (L + dp, dp) if clamp == 'mirror' else (L, dp / 2)


def clamped_lattice(nt, L=1.0, t=0.1, Lc=0.2):
    """ex9's dry plate: a lattice of spacing t/nt over the span [0, L] and the clamps of length Lc beyond each end, and
    the free (span) particles"""
    dp = t / nt
    X, Y = np.meshgrid(np.arange(-Lc + dp / 2, L + Lc, dp), -t + dp * (np.arange(nt) + 0.5))
    P = np.c_[X.ravel(), Y.ravel()]
    return P, np.where((P[:, 0] > 0) & (P[:, 0] < L))[0]


def clamped_operator(nt, hf, mode, L=1.0, t=0.1, Lc=0.2, E=1e8, nu=0.3, clamp='elastic', pressure='var'):
    """the dry clamped plate's lattice (ex9's), its free particles and the operator on their dofs (2a + d order).
    clamp 'elastic': the clamps are fixed particles (Rift's default); 'mirror': each clamp particle takes the
    reversed displacement of its mirror image across a face through the clamp's column next to the span, which
    stays fixed (Rift's -rift_rock_clamp_mirror); 'mirror_gap': the same across the faces where the two lattices
    meet (x = 0 and L), which frees the alternating zero-energy mode (docs/bending.md, The mirror clamp)"""
    dp = t / nt
    P, free = clamped_lattice(nt, L, t, Lc)
    image = None
    if clamp in ('mirror', 'mirror_gap'):
        x0 = -dp / 2 if clamp == 'mirror' else 0.0
        cell = {(int(round(2 * x / dp)), int(round(2 * y / dp))): a for a, (x, y) in enumerate(P)}
        isfree = (P[:, 0] > 0) & (P[:, 0] < L)
        xm = np.where(P[:, 0] < 0, 2 * x0 - P[:, 0], 2 * (L - x0) - P[:, 0])
        image = np.array([-1 if isfree[a] else cell.get((int(round(2 * xm[a] / dp)), int(round(2 * P[a, 1] / dp))), -1)
                          for a in range(len(P))])
        image = np.where((image >= 0) & isfree[np.maximum(image, 0)], image, -1)  # a held column is its own image: fixed
    dofs = np.ravel([[2 * a, 2 * a + 1] for a in free])
    return P, free, stiffness(P, dp, hf * dp, mode, E, nu, dofs, image, pressure)[dofs]


def static(nt, hf, mode, L=1.0, t=0.1, Lc=0.2, E=1e8, nu=0.3, rho=2000, g=9.81, clamp='elastic', profile=False, pressure='var'):
    """midspan deflection of the dry clamped plate (ex9's defaults), and the beam theories for the clamp's span
    (clamp_span); clamp and pressure as in clamped_operator ('raw': as Rift steps it).  profile: also the midline deflection (mean over each column)
    against x"""
    dp = t / nt
    P, free, K = clamped_operator(nt, hf, mode, L, t, Lc, E, nu, clamp, pressure)
    f = np.zeros((len(free), 2))
    f[:, 1] = -rho * g * dp * dp
    u = np.linalg.lstsq(K, -f.ravel(), rcond=1e-12)[0].reshape(-1, 2)  # lstsq: mirror_gap's operator is singular
    w = -u[np.abs(P[free, 0] - L / 2) < 0.6 * dp, 1].mean()
    Ls = clamp_span(clamp, L, dp)[0]
    wEB, wT = wEB0(Ls, t, E, nu, rho, g), wT0(Ls, t, E, nu, rho, g)
    if profile:
        xs = np.unique(np.round(P[free, 0], 12))
        return w, wEB, wT, xs, np.array([-u[np.isclose(P[free, 0], x), 1].mean() for x in xs])
    return w, wEB, wT


def softest(nt, hf, mode, clamp):
    """the smallest |eigenvalue| of the clamped plate's operator over that with Rift's fixed clamp: 0 where the clamp
    leaves a zero-energy mode"""
    lam = [np.abs(np.linalg.eigvals(clamped_operator(nt, hf, mode, clamp=c)[2])).min() for c in (clamp, 'elastic')]
    return lam[0] / lam[1]


def continuum(nx, ny, L=1.0, t=0.1, E=1e8, nu=0.3, rho=2000, g=9.81):
    """the plane-strain continuum of the dry clamped plate: bilinear finite elements on an nx x ny grid, the faces
    x = 0 and x = L fixed, the plate's weight as body force.  The midline deflection (mean over each column of
    nodes) at the nodes' x"""
    import scipy.sparse as sp
    import scipy.sparse.linalg as spl
    lam, mu = E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))
    C = np.array([[lam + 2 * mu, lam, 0], [lam, lam + 2 * mu, 0], [0, 0, mu]])
    hx, hy = L / nx, t / ny
    Ke = np.zeros((8, 8))
    for xi in (-1 / np.sqrt(3), 1 / np.sqrt(3)):
        for eta in (-1 / np.sqrt(3), 1 / np.sqrt(3)):
            dN = 0.25 * np.array([[eta - 1, 1 - eta, 1 + eta, -1 - eta], [xi - 1, -1 - xi, 1 + xi, 1 - xi]]) * np.array([[2 / hx], [2 / hy]])
            B = np.zeros((3, 8))
            B[0, 0::2], B[1, 1::2], B[2, 0::2], B[2, 1::2] = dN[0], dN[1], dN[1], dN[0]
            Ke += B.T @ C @ B * hx * hy / 4
    I, J = np.meshgrid(np.arange(nx), np.arange(ny))
    n0 = (J * (nx + 1) + I).ravel()
    nodes = np.c_[n0, n0 + 1, n0 + nx + 2, n0 + nx + 1]
    d = np.repeat(2 * nodes, 2, axis=1) + np.tile([0, 1], 4)
    N = (nx + 1) * (ny + 1)
    K = sp.csr_matrix((np.tile(Ke.ravel(), len(d)), (np.repeat(d, 8, axis=1).ravel(), np.tile(d, 8).ravel())), shape=(2 * N, 2 * N))
    f = np.zeros(2 * N)
    np.add.at(f, d[:, 1::2].ravel(), -rho * g * hx * hy / 4)
    col = np.arange(N) % (nx + 1)
    fr = np.repeat((col > 0) & (col < nx), 2)
    u = np.zeros(2 * N)
    u[fr] = spl.spsolve(K[fr][:, fr].tocsc(), f[fr])
    return np.arange(nx + 1) * hx, -u[1::2].reshape(ny + 1, nx + 1).mean(axis=0)


@functools.lru_cache(maxsize=None)
def continuum_midspan(n=(100, 200, 400), L=1.0):
    """the continuum's midspan deflection, extrapolated from grids of n x n/10 elements (Richardson, order 2), with
    the last grid's profile"""
    ws = []
    for nx in n:
        xs, w = continuum(nx, nx // 10, L=L)
        ws.append(w[nx // 2])
    return ws[-1] + (ws[-1] - ws[-2]) / 3, xs, w


def split(nt, hf, mode, clamp='elastic', L=1.0):
    """the clamped plate's midspan error against the continuum of the clamp's span (clamp_span), split: the SPH
    midline profile fitted as a (the continuum's profile) + b s (Ls - s), s from the span's end, the second term
    being the mode that an end rotation adds.  Returns (error, bending share a - 1, root-rotation share
    b Ls^2/4 / w_continuum)"""
    Ls, s0 = clamp_span(clamp, L, 0.1 / nt)
    wc, xc, pc = continuum_midspan(L=Ls)
    w, _, _, xs, px = static(nt, hf, mode, clamp=clamp, profile=True)
    s = xs - 0.1 / nt / 2 + s0
    A = np.c_[np.interp(s, xc, pc), s * (Ls - s)]
    (a, b), *_ = np.linalg.lstsq(A, px, rcond=None)
    return w / wc - 1, a - 1, b * Ls * Ls / 4 / wc


def modal(nt, hf, mode, L=0.4, t=0.02, E=2e6, nu=0.3975, rho=1000):
    """first bending frequency of the free-free plate (ex5 -rift_plate_free -rift_plate_length 0.4), and the theories"""
    dp = t / nt
    P = plate_lattice(L, t, nt)
    K = stiffness(P, dp, hf * dp, mode, E, nu, range(2 * len(P)))
    ev, vec = np.linalg.eigh(-0.5 * (K + K.T) / (rho * dp * dp))
    k = [i for i in range(3, 12) if np.abs(vec[1::2, i]).sum() > np.abs(vec[0::2, i]).sum()][0]  # after the rigid modes
    wEB = wEB_freefree(L, t, E, nu, rho)
    return np.sqrt(ev[k]), wEB, timoshenko(L, t, E, nu, rho, 'ff')


def geometric_stiffness(P, dp, h, S):
    """G (2N x 2N, dof d N + a) with the force of a fixed stress field on moved particles, df = -G u: the linearised
    sum_b V_a V_b (S_a + S_b) grad_a W_ab (Rift's stress divergence without the correction), whose kernel Hessian
    turns tension unstable where W'' > 0 (Swegle et al. 1995).  S: the particles' stresses, N x 2 x 2"""
    V, N = dp * dp, len(P)
    e = P[:, None, :] - P[None, :, :]
    r = np.linalg.norm(e, axis=2)
    q = r / h
    _, dw = cubic(q)
    d2w = cubic_d2(q)
    nb = (r < 2 * h) & (r > 0)
    rr = np.where(nb, r, 1)
    W1, W2, n = np.where(nb, dw / h**3, 0), np.where(nb, d2w / h**4, 0), e / rr[..., None]
    nn = n[..., :, None] * n[..., None, :]
    H = W2[..., None, None] * nn + (W1 / rr)[..., None, None] * (np.eye(2) - nn)  # the Hessian of W_ab in x_a
    M = V * V * np.einsum('abij,abjk->abik', S[:, None] + S[None, :], H)
    G = np.zeros((2 * N, 2 * N))
    for i in range(2):
        for j in range(2):
            B = M[:, :, i, j] * nb
            B[np.diag_indices(N)] = -B.sum(axis=1)
            G[i * N:(i + 1) * N, j * N:(j + 1) * N] = B
    return G


def geometric_fd_error(nt=4, dp=0.01, hf=1.3, sxx=1e4):
    """geometric_stiffness against central differences of the stress-divergence sum it linearises (a 10 x nt lattice
    under a uniform sigma_xx, a random displacement of 1e-6 dp): the relative difference"""
    h, V = hf * dp, dp * dp
    X, Y = np.meshgrid(np.arange(dp / 2, 10 * dp, dp), dp * (np.arange(nt) + 0.5))
    P = np.c_[X.ravel(), Y.ravel()]
    S = np.zeros((len(P), 2, 2))
    S[:, 0, 0] = sxx

    def force(Q):
        e = Q[:, None, :] - Q[None, :, :]
        r = np.linalg.norm(e, axis=2)
        nb = (r < 2 * h) & (r > 0)
        gW = np.where(nb[..., None], e * (cubic(r / h)[1] / h**3 / np.where(nb, r, 1))[..., None], 0)
        return V * V * np.einsum('abij,abj->ai', S[:, None] + S[None, :], gW)
    u = 1e-6 * dp * np.random.default_rng(1).standard_normal(P.shape)
    df = (force(P + u) - force(P - u)) / 2
    pred = -geometric_stiffness(P, dp, h, S) @ np.r_[u[:, 0], u[:, 1]]
    return np.linalg.norm(pred - np.r_[df[:, 0], df[:, 1]]) / np.linalg.norm(df)


def tensile(nt, hf=1.3, L=1.0, t=0.1, Lc=0.2, E=1e8, nu=0.3, rho=2000, g=9.81, uniform=None):
    """the tensile instability of the unstabilised clamped plate (ex9's, dry, fixed clamp, no artificial stress): the
    static stress of its own weight (or a uniform sigma_xx = uniform), and the smallest load factor lambda at which
    the stiffness with lambda times that stress's geometric stiffness loses its definiteness (symmetric operator,
    corrected continuity).  Returns (lambda, the stress sigma_xx averaged over the mode, the mode's column-to-column
    ratio |u_a + u_b|^2 / |u_a - u_b|^2 (0: alternating), the u_x share of the mode)"""
    import scipy.linalg as sl
    dp, h = t / nt, hf * t / nt
    V = dp * dp
    P, free = clamped_lattice(nt, L, t, Lc)
    N = len(P)
    dofs = np.r_[free, N + free]
    K = dynamic_operator(P, dp, h, 'lin', 'var', E, nu)
    u = np.zeros(2 * N)
    u[dofs] = np.linalg.solve(K[np.ix_(dofs, dofs)], np.r_[np.zeros(len(free)), np.full(len(free), rho * g * V)])
    om = weights(P, dp, h, 'lin')
    gx, gy = [(V * (uc[None, :] - uc[:, None])[..., None] * om).sum(1) for uc in (u[:N], u[N:])]
    Kb, Gs = E / (3 * (1 - 2 * nu)), E / (2 * (1 + nu))
    exx, eyy, exy = gx[:, 0], gy[:, 1], 0.5 * (gx[:, 1] + gy[:, 0])
    S = np.zeros((N, 2, 2))
    S[:, 0, 0], S[:, 1, 1] = Kb * (exx + eyy) + 2 * Gs * (exx - (exx + eyy) / 3), Kb * (exx + eyy) + 2 * Gs * (eyy - (exx + eyy) / 3)
    S[:, 0, 1] = S[:, 1, 0] = 2 * Gs * exy
    if uniform is not None:
        S[:] = 0
        S[:, 0, 0] = uniform
    A = -K[np.ix_(dofs, dofs)]
    B = geometric_stiffness(P, dp, h, S)[np.ix_(dofs, dofs)]
    mu, vec = sl.eigh(0.5 * (B + B.T), 0.5 * (A + A.T))  # the stiffness A + lambda B is singular at lambda = -1/mu
    k = np.argmin(mu)
    v, nf = vec[:, k], len(free)
    amp = v[:nf] ** 2 + v[nf:] ** 2
    cell = {(int(round(2 * x / dp)), int(round(2 * y / dp))): i for i, (x, y) in enumerate(P[free])}
    pairs = [(i, cell[(ix + 2, iy)]) for (ix, iy), i in cell.items() if (ix + 2, iy) in cell]
    same = sum((v[c * nf + i] + v[c * nf + j]) ** 2 for i, j in pairs for c in (0, 1))
    diff = sum((v[c * nf + i] - v[c * nf + j]) ** 2 for i, j in pairs for c in (0, 1))
    return -1 / mu[k], (amp * S[free, 0, 0]).sum() / amp.sum(), same / diff, (v[:nf] ** 2).sum() / (v ** 2).sum()


def wEB0(L=1.0, t=0.1, E=1e8, nu=0.3, rho=2000, g=9.81):
    """Euler-Bernoulli midspan deflection of the dry clamped plate (ex9's defaults)"""
    return rho * g * t * L**4 / (384 * E * t**3 / (12 * (1 - nu**2)))


def wT0(L=1.0, t=0.1, E=1e8, nu=0.3, rho=2000, g=9.81):
    """the Timoshenko beam model's midspan deflection of the dry clamped plate"""
    return timoshenko(L, t, E, nu, rho, 'cc', q=rho * g * t)


def main(argv):
    what = argv[1] if len(argv) > 1 else 'check'
    nts = [int(a) for a in argv[2:]] or [3, 4, 5]
    if what == 'beam':
        E, nu, t, L = 1e8, 0.3, 0.1, 1.0
        q = 2000 * 9.81 * t
        print('clamped plate (ex9), L/t 10: Timoshenko / Euler-Bernoulli deflection %.4f' % (timoshenko(L, t, E, nu, 2000, 'cc', q=q) / (q * L**4 / (384 * E * t**3 / (12 * (1 - nu**2))))))
        E, nu, rho, H = 2e6, 0.3975, 1000, 0.02
        for bc, L, kL in [('cf', 0.2, 1.875104069), ('ff', 0.4, 4.730040745), ('ff', 0.2, 4.730040745)]:
            wEB = (kL / L) ** 2 * np.sqrt(E * H**2 / (12 * rho * (1 - nu**2)))
            print('%s plate (ex5), L/H %g: Timoshenko / Euler-Bernoulli period %.4f' % ({'cf': 'cantilever', 'ff': 'free-free'}[bc], L / H, wEB / timoshenko(L, H, E, nu, rho, bc)))
        return 0
    if what == 'clamp':
        wc, _, _ = continuum_midspan((100, 200, 400, 800))
        print('continuum (plane strain, bilinear elements to 800 x 80, extrapolated): midspan deflection %.5e m, '
              '%+.2f %% vs Euler-Bernoulli, %+.2f %% vs Timoshenko' % (wc, 100 * (wc / wEB0() - 1), 100 * (wc / wT0() - 1)))
        for mode in ('lin', 'quad'):
            for nt in nts:
                for clamp in ('elastic', 'mirror', 'mirror_gap'):
                    e, eb, er = split(nt, 1.3, mode, clamp)
                    print('%-4s t/dp %2d h/dp 1.3, %-10s clamp: %+6.1f %% vs the continuum = bending %+6.1f %% + root rotation %+6.1f %%'
                          '%s' % (mode, nt, clamp, 100 * e, 100 * eb, 100 * er, ', softest mode %.1e of the fixed clamp\'s' % softest(nt, 1.3, mode, clamp)
                                  if clamp != 'elastic' and mode == 'lin' and nt <= 6 else ''), flush=True)
        return 0
    if what == 'stability':
        for mode in ('lin', 'quad'):
            for pressure in ('raw', 'var'):
                for nt in nts:
                    for hf in (1.0, 1.3):
                        wmax, g, gh = stability(nt, hf, mode, pressure)
                        print('%-4s pressure %-3s t/dp %2d h/dp %.1f: omega_max h/c %.3f, fastest growth %.2e x the first bending '
                              'frequency (%.2e c/h)' % (mode, pressure, nt, hf, wmax, g, gh), flush=True)
        for pressure in ('raw', 'var'):  # ex9's material (E 1e8, nu 0.3, rho 2000), t/dp 5, h/dp 1.3
            wmax, _, gh = stability(5, 1.3, 'lin', pressure, L=1.0, t=0.1, E=1e8, nu=0.3, rho=2000)
            print('ex9 material, lin pressure %s t/dp 5 h/dp 1.3: omega_max h/c %.3f, fastest growth %.3g c/h' % (pressure, wmax, gh))
            if pressure == 'var':
                for cfl in (0.35, 0.3, 0.25, 0.2, 0.15, 0.1):
                    print('  kick-drift-kick at rock CFL %.2f: omega_max dt %.3f, %.3g e-folds per step' % (cfl, wmax * cfl, kdk_growth(wmax * cfl)))
        return 0
    if what == 'tensile':
        for nt in nts:
            lam, sm, alt, ux = tensile(nt)
            lu, _, altu, _ = tensile(nt, uniform=1e4)
            print('t/dp %2d h/dp 1.3: the clamped plate under its weight turns unstable at %.2f times it (the mode: sigma_xx %+.3g Pa '
                  'where it lives, column to column %.4f, u_x %.0f %%); under a uniform tension the critical sigma_xx is %.3g Pa '
                  '(%.2e E, column to column %.4f)' % (nt, lam, sm, alt, 100 * ux, 1e4 * lu, 1e4 * lu / 1e8, altu), flush=True)
        return 0
    if what in ('static', 'modal'):
        for mode in ('lin', 'quad'):
            for nt in nts:
                for hf in (1.0, 1.3):
                    if what == 'static':
                        w, wEB, wT = static(nt, hf, mode)
                        print('%-4s t/dp %2d h/dp %.1f: deflection %+6.1f %% vs Euler-Bernoulli, %+6.1f %% vs Timoshenko' % (mode, nt, hf, 100 * (w / wEB - 1), 100 * (w / wT - 1)), flush=True)
                    else:
                        w, wEB, wT = modal(nt, hf, mode)
                        print('%-4s t/dp %2d h/dp %.1f: period %+6.1f %% vs Euler-Bernoulli, %+6.1f %% vs Timoshenko' % (mode, nt, hf, 100 * (wEB / w - 1), 100 * (wT / w - 1)), flush=True)
        return 0
    # check: the findings of docs/bending.md at t/dp = 3, h/dp = 1.3 (free-free) and t/dp 3 static
    ok = True
    w, wEB, wT = modal(3, 1.3, 'lin')
    e_lin = wT / w - 1
    w, wEB, wT = modal(3, 1.3, 'quad')
    e_quad = wT / w - 1
    ws, wsEB, wsT = static(3, 1.3, 'lin')
    wc, _, _ = continuum_midspan()
    e_el, eb_el, er_el = split(3, 1.3, 'quad', 'elastic')
    e_mi, _, _ = split(3, 1.3, 'quad', 'mirror')
    e_ml, eb_ml, er_ml = split(3, 1.3, 'lin', 'mirror')
    e_lf, _, _ = split(3, 1.3, 'lin', 'elastic')
    z_gap, z_col = softest(3, 1.3, 'lin', 'mirror_gap'), softest(3, 1.3, 'lin', 'mirror')
    l3, s3, a3, _ = tensile(3)
    l5, s5, a5, u5 = tensile(5)
    _, _, g_raw = stability(3, 1.0, 'lin', 'raw')
    _, _, g_var = stability(3, 1.0, 'lin', 'var')
    _, _, g_qvar = stability(3, 1.0, 'quad', 'var')
    for name, val, lo, hi in [('the continuum / Timoshenko, clamped plate', wc / wsT, 0.98, 1.0),
                              ('quadratic weights, fixed-particle clamp: error vs the continuum', e_el, 0.30, 0.60),
                              ('  of which the root rotation', er_el, 0.25, 0.60),
                              ('  of which the bending', eb_el, -0.05, 0.10),
                              ('quadratic weights, mirror clamp: error vs the continuum of its span', e_mi, 0.0, 0.15),
                              ('linear weights, mirror clamp: root rotation share (the root no longer turns; over-stiff at t/dp 3)', er_ml, -0.40, 0.0),
                              ('linear weights, mirror clamp: error vs the continuum of its span / the fixed clamp\'s', e_ml / e_lf, 0.5, 0.75),
                              ('mirror clamp with the faces between the lattices: softest mode / the fixed clamp\'s (zero-energy mode)', z_gap, 0.0, 1e-6),
                              ('mirror clamp with the faces on the held columns: softest mode / the fixed clamp\'s', z_col, 0.3, 10.0),
                              ('geometric stiffness against central differences of the sum it linearises (relative; a 10 x 4 lattice, t/dp 4)', geometric_fd_error(), 0.0, 1e-6),
                              ('tensile instability: critical load factor of the plate under its weight', l3, 30, 80),
                              ('  the same at t/dp 5', l5, 8, 16),
                              ('  its mode at t/dp 5 lives in tension (sigma_xx averaged over it, Pa)', s5, 5e3, 1e6),
                              ('  alternates column to column (|u_a + u_b|^2 / |u_a - u_b|^2, at t/dp 5)', a5, 0.0, 0.01),
                              ('  along the span (u_x share, at t/dp 5)', u5, 0.8, 1.0),
                              ('linear correction, free-free period error vs Timoshenko', e_lin, 0.40, 0.80),
                              ('quadratic weights, free-free period error vs Timoshenko', e_quad, 0.0, 0.10),
                              ('linear correction, clamped deflection error vs Timoshenko', ws / wsT - 1, 0.8, 3.0),
                              ('Timoshenko / Euler-Bernoulli, clamped plate', wsT / wsEB, 1.130, 1.145),
                              ('kernel-sum continuity (Rift\'s): fastest growth (c/h), free-free, h/dp 1.0', g_raw, 5e-3, 5e-2),
                              ('corrected continuity: fastest growth (c/h)', g_var, 0.0, 1e-6),
                              ('quadratic weights, corrected continuity: fastest growth (c/h)', g_qvar, 0.0, 1e-6),
                              ('kick-drift-kick, e-folds per step at omega dt 0.1 (about (omega dt)^4/4)', kdk_growth(0.1), 2.4e-5, 2.7e-5)]:
        good = lo <= val <= hi
        ok = ok and good
        print('check: %s%s: %.4g in [%g, %g]: %s' % (name, '' if 't/dp' in name else ' at t/dp 3', val, lo, hi, 'PASS' if good else 'FAIL'))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main(sys.argv))
