/* Mixed-precision trial (docs/performance.md, "Mixed precision"): the rock pair sums of Rift's vectorised loop
   (RHS_Rock_SIMD: the corrected velocity gradient, continuity, momentum with Monaghan viscosity and the stress
   divergence, artificial stress n = 4, cubic spline) computed once with double and once with float pair
   arithmetic on the same state, both compiler-vectorised over padded per-particle bond lists (W lanes: as many
   as one 256-bit register holds, 4 doubles or 8 floats).  Positions stay double: the pair's x_ab is taken in
   double and then rounded, so float sees the relative position only ("float pair arithmetic on positions
   relative to the cell").  Reports the time of each (alternating, best of -reps) and the largest relative
   difference of the float sums from the double ones.

     precision [-n 270] [-hdp 1.0] [-reps 5] [-sweeps 20]

   Prints: PRECISION particles=<n> bonds_per_particle=<k> double_s=<t> float_s=<t> speedup=<d/f>
           max_rel_acc=<e> max_rel_drho=<e> max_rel_L=<e> interior_rel_acc=<e> interior_rel_drho=<e> interior_rel_L=<e> */
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace
{
struct Lattice {
  int                 n = 0, N = 0;
  double              dp = 0.2, h = 0.2, rho0 = 2450;
  std::vector<double> X, Y, VX, VY, R, S; /* S: 7 per particle, (S B)/rho^2 (4) and R/rho^2 (3) */
  std::vector<int>    bond;               /* padded to a multiple of 8 with the phantom N */
  std::vector<int>    start;
};

void Make(Lattice &L, int n, double hdp)
{
  L.n = n, L.N = n * n, L.h = hdp * L.dp;
  const int N = L.N;
  L.X.resize(N + 1), L.Y.resize(N + 1), L.VX.resize(N + 1), L.VY.resize(N + 1), L.R.resize(N + 1), L.S.resize(7 * (size_t)(N + 1));
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) { /* a perturbed lattice under a smooth stress and velocity field */
      const int k = j * n + i;
      L.X[k] = (i + 0.5 + 0.02 * std::sin(1.7 * j + 0.3 * i)) * L.dp, L.Y[k] = (j + 0.5 + 0.02 * std::cos(0.9 * i)) * L.dp;
      L.VX[k] = 1e-3 * std::sin(0.1 * j), L.VY[k] = 1e-3 * std::cos(0.13 * i), L.R[k] = L.rho0 * (1 + 1e-4 * std::sin(0.05 * (i + j)));
      const double ir2 = 1 / (L.R[k] * L.R[k]), sxx = -2e6 * (1 + 0.1 * std::sin(0.07 * i)), syy = -1.2e6, sxy = 3e5 * std::cos(0.05 * j);
      double *s = &L.S[7 * (size_t)k];
      s[0] = sxx * ir2, s[1] = sxy * ir2, s[2] = sxy * ir2, s[3] = syy * ir2, s[4] = 0.2 * std::fabs(sxx) * ir2 * 1e-2, s[5] = 0, s[6] = 0;
    }
  /* the phantom: beyond every support, no mass; not at 1e30 as Rift's double loops have it: in float r^2 (r^2 +
     eta^2) overflows there and 0 * inf gives NaN */
  L.X[N] = L.Y[N] = 1e4, L.VX[N] = L.VY[N] = 0, L.R[N] = 1;
  for (int c = 0; c < 7; c++) L.S[7 * (size_t)N + c] = 0;
  const double rl = 2 * L.h + 0.3 * L.dp, rl2 = rl * rl;
  const int    reach = (int)std::ceil(rl / L.dp) + 1;
  L.start.assign(N + 1, 0), L.bond.clear();
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) {
      const int k = j * n + i;
      for (int jj = std::max(0, j - reach); jj <= std::min(n - 1, j + reach); jj++)
        for (int ii = std::max(0, i - reach); ii <= std::min(n - 1, i + reach); ii++) {
          const int b = jj * n + ii;
          if (b == k) continue;
          const double dx = L.X[k] - L.X[b], dy = L.Y[k] - L.Y[b];
          if (dx * dx + dy * dy < rl2) L.bond.push_back(b);
        }
      while ((L.bond.size() - L.start[k]) % 8) L.bond.push_back(N);
      L.start[k + 1] = (int)L.bond.size();
    }
}

/* the pair sums of one sweep with pair arithmetic in T, W lanes; out: 7 per particle (acc 2, drho, L 4) */
template <typename T, int W>
void Sweep(const Lattice &L, std::vector<double> &out)
{
  const T      h = (T)L.h, ih = (T)(1 / L.h), eta2 = (T)(0.01 * L.h * L.h), f1 = (T)(10.0 / (7.0 * M_PI) / (L.h * L.h * L.h)), m = (T)(L.rho0 * L.dp * L.dp);
  const T      ac = (T)(1.0 * 1271.0), beta = (T)0, sig = (T)(10.0 / (7.0 * M_PI)), fs = (T)(1.0 / (0.25 * std::pow(2.0 - L.dp / L.h, 3) - std::pow(std::max(1.0 - L.dp / L.h, 0.0), 3)));
  const int    N = L.N;
  const double *X = L.X.data(), *Y = L.Y.data(), *VX = L.VX.data(), *VY = L.VY.data(), *R = L.R.data(), *S = L.S.data();
  const int    *bond = L.bond.data();
  for (int a = 0; a < N; a++) {
    const double xa = X[a], ya = Y[a], vxa = VX[a], vya = VY[a];
    const T      ra = (T)R[a], s0 = (T)S[7 * a], s1 = (T)S[7 * a + 1], s2 = (T)S[7 * a + 2], s3 = (T)S[7 * a + 3], q0 = (T)S[7 * a + 4], q1 = (T)S[7 * a + 5], q2 = (T)S[7 * a + 6];
    alignas(64) T ax[W] = {}, ay[W] = {}, dr[W] = {}, l0[W] = {}, l1[W] = {}, l2[W] = {}, l3[W] = {};
    for (int k = L.start[a]; k < L.start[a + 1]; k += W) {
#pragma omp simd simdlen(W)
      for (int l = 0; l < W; l++) {
        const int b  = bond[k + l];
        const T   dx = (T)(xa - X[b]), dy = (T)(ya - Y[b]), dvx = (T)(vxa - VX[b]), dvy = (T)(vya - VY[b]); /* relative: rounded after the difference */
        const T   r2 = dx * dx + dy * dy, vdx = dvx * dx + dvy * dy, rb = (T)R[b], rr = std::sqrt(r2), rs = ra + rb, re = r2 + eta2, inv = (T)1 / (rr * re * rs);
        const T   q = rr * ih, t = std::max((T)2 - q, (T)0), u = std::max((T)1 - q, (T)0), w = sig * ((T)0.25 * t * t * t - u * u * u), dw = sig * ((T)3 * u * u - (T)0.75 * t * t);
        const T   mu = h * std::min(vdx, (T)0) * rs * rr * inv, pi = (T)2 * mu * (beta * mu - ac) * re * rr * inv;
        const T   dWr = dw * f1 * re * rs * inv, fm = m * dWr, gv = m / rb * dWr;
        T         fn = w * fs;
        fn *= fn, fn *= fn;
        const T sb0 = (T)S[7 * b], sb1 = (T)S[7 * b + 1], sb2 = (T)S[7 * b + 2], sb3 = (T)S[7 * b + 3], rb0 = (T)S[7 * b + 4], rb1 = (T)S[7 * b + 5], rb2 = (T)S[7 * b + 6];
        const T sx = (s0 + sb0 + (q0 + rb0) * fn - pi) * dx + (s1 + sb1 + (q2 + rb2) * fn) * dy;
        const T sy = (s2 + sb2 + (q2 + rb2) * fn) * dx + (s3 + sb3 + (q1 + rb1) * fn - pi) * dy;
        ax[l] += fm * sx, ay[l] += fm * sy, dr[l] += fm * vdx;
        l0[l] -= gv * dvx * dx, l1[l] -= gv * dvx * dy, l2[l] -= gv * dvy * dx, l3[l] -= gv * dvy * dy;
      }
    }
    double o[7] = {0, 0, 0, 0, 0, 0, 0};
    for (int l = 0; l < W; l++) o[0] += ax[l], o[1] += ay[l], o[2] += dr[l], o[3] += l0[l], o[4] += l1[l], o[5] += l2[l], o[6] += l3[l];
    for (int c = 0; c < 7; c++) out[7 * (size_t)a + c] = o[c];
  }
}
} // namespace

int main(int argc, char **argv)
{
  int    n = 270, reps = 5, sweeps = 20;
  double hdp = 1.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "-n")) n = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "-hdp")) hdp = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "-reps")) reps = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "-sweeps")) sweeps = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "precision: unknown option %s (use -n, -hdp, -reps, -sweeps)\n", argv[i]);
      return 2;
    }
  }
  if (n < 8 || reps < 1 || sweeps < 1 || !(hdp >= 0.5 && hdp <= 2)) {
    std::fprintf(stderr, "precision: -n >= 8, -reps >= 1, -sweeps >= 1, -hdp in [0.5, 2]\n");
    return 2;
  }
  Lattice L;
  Make(L, n, hdp);
  std::vector<double> od((size_t)L.N * 7), of((size_t)L.N * 7);
  double              td = 1e300, tf = 1e300;
  for (int r = 0; r < reps; r++) { /* alternating, best of reps */
    auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < sweeps; s++) Sweep<double, 4>(L, od);
    auto t1 = std::chrono::steady_clock::now();
    for (int s = 0; s < sweeps; s++) Sweep<float, 8>(L, of);
    auto t2 = std::chrono::steady_clock::now();
    td = std::min(td, std::chrono::duration<double>(t1 - t0).count());
    tf = std::min(tf, std::chrono::duration<double>(t2 - t1).count());
  }
  /* differences relative to the scale of each quantity (a sum near zero has no relative error of its own):
     over the whole block, where the free edges dominate, and over the interior (4 dp from the edges), where the
     sums are the small differences of large pair terms that float arithmetic has to resolve */
  double    scale[2][3] = {{0, 0, 0}, {0, 0, 0}}, err[2][3] = {{0, 0, 0}, {0, 0, 0}};
  const int grp[7] = {0, 0, 1, 2, 2, 2, 2};
  for (int pass = 0; pass < 2; pass++)
    for (size_t i = 0; i < od.size(); i++) {
      const int a = (int)(i / 7), ii = a % n, jj = a / n, g = grp[i % 7];
      const bool inner = ii >= 4 && ii < n - 4 && jj >= 4 && jj < n - 4;
      for (int z = 0; z < (inner ? 2 : 1); z++) {
        if (pass == 0) scale[z][g] = std::max(scale[z][g], std::fabs(od[i]));
        else err[z][g] = std::max(err[z][g], std::fabs(od[i] - of[i]) / scale[z][g]);
      }
    }
  std::printf("PRECISION particles=%d bonds_per_particle=%.2f double_s=%.4f float_s=%.4f speedup=%.3f max_rel_acc=%.2e max_rel_drho=%.2e max_rel_L=%.2e interior_rel_acc=%.2e interior_rel_drho=%.2e interior_rel_L=%.2e\n", L.N, (double)L.bond.size() / L.N, td, tf, td / tf, err[0][0], err[0][1], err[0][2], err[1][0], err[1][1], err[1][2]);
  return 0;
}
