/* Bare speed ceilings of Rift's two SPH loops (docs/performance.md): the same arithmetic per particle and per
   pair as Rift's rock and water right-hand sides, written as plainly as possible (one core, no MPI, no PETSc,
   plain arrays, one static Verlet list of support + skin built once), timed over whole kick-drift-kick steps.
   What Rift adds on top (modules, ghosts, checks, list rebuilds) is the gap between the two rates.

     ceiling -phase rock  [-n 270] [-hdp 1.3] [-mode gather|symmetric] [-skin 0.3] [-steps 100]
     ceiling -phase water [-nx 187 -ny 374] [-hdp 1.5] [-mode gather|symmetric] [-skin 0.3] [-steps 100]

   rock: a 2D block n x n of elastic rock at rest with a small velocity field (cubic spline; velocity gradient
   with the Randles-Libersky correction, continuity, momentum with Monaghan viscosity and artificial stress
   (n = 4) and the corrected stress divergence sum m_b (S_a B_a + S_b B_b) grad W; Jaumann update with tau_zz);
   water: a column nx x ny of still water (Tait EOS, continuity with density diffusion, momentum with viscosity).
   gather: every particle sums over its whole list (as Rift does, for rank-independent sums); symmetric: every
   pair once, added to both.  Prints one line:
     CEILING phase=<p> mode=<m> hdp=<h> particles=<n> steps=<s> pairs_per_particle=<k> psps=<particle-steps per s> */
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{
struct Args {
  std::string phase = "rock", mode = "gather";
  int         n = 270, nx = 187, ny = 374, steps = 100;
  double      hdp = -1, skin = 0.3;
};

/* cubic spline (docs/physics.md §1), h = 1: W(q) and dW/dq */
inline double Wc(double q) { return q < 1 ? 1 - 1.5 * q * q + 0.75 * q * q * q : (q < 2 ? 0.25 * (2 - q) * (2 - q) * (2 - q) : 0.0); }
inline double dWc(double q) { return q < 1 ? -3 * q + 2.25 * q * q : (q < 2 ? -0.75 * (2 - q) * (2 - q) : 0.0); }

/* the static list: for particle i the neighbours j != i within support + skin, CSR */
void BuildList(const std::vector<double> &x, const std::vector<double> &y, double rl, bool half, std::vector<int> &off, std::vector<int> &nbr)
{
  const int n = (int)x.size();
  double    xmin = 1e300, ymin = 1e300, xmax = -1e300, ymax = -1e300;
  for (int i = 0; i < n; i++) xmin = std::min(xmin, x[i]), xmax = std::max(xmax, x[i]), ymin = std::min(ymin, y[i]), ymax = std::max(ymax, y[i]);
  const int         cx = (int)((xmax - xmin) / rl) + 1, cy = (int)((ymax - ymin) / rl) + 1;
  std::vector<int>  head((size_t)cx * cy + 1, 0), order(n), cell(n);
  for (int i = 0; i < n; i++) cell[i] = (int)((x[i] - xmin) / rl) + cx * (int)((y[i] - ymin) / rl), head[cell[i] + 1]++;
  for (int c = 0; c < cx * cy; c++) head[c + 1] += head[c];
  std::vector<int> pos(head.begin(), head.end() - 1);
  for (int i = 0; i < n; i++) order[pos[cell[i]]++] = i;
  off.assign(n + 1, 0);
  nbr.clear();
  for (int i = 0; i < n; i++) {
    const int ci = cell[i] % cx, cj = cell[i] / cx;
    for (int dj = -1; dj <= 1; dj++)
      for (int di = -1; di <= 1; di++) {
        const int a = ci + di, b = cj + dj;
        if (a < 0 || a >= cx || b < 0 || b >= cy) continue;
        for (int k = head[a + cx * b]; k < head[a + cx * b + 1]; k++) {
          const int j = order[k];
          if (j == i || (half && j < i)) continue;
          const double dx = x[i] - x[j], dy = y[i] - y[j];
          if (dx * dx + dy * dy < rl * rl) nbr.push_back(j);
        }
      }
    off[i + 1] = (int)nbr.size();
  }
}

/* elastic rock, 2D plane strain; state x, y, vx, vy, rho, txx, tyy, txy, tzz (9 values, as Rift's) */
double Rock(const Args &a, long *npair, int *np)
{
  const int    n = a.n, N = n * n;
  const double dp = 0.2, hfac = a.hdp > 0 ? a.hdp : 1.3, h = hfac * dp, rc = 2 * h, rho0 = 2500, E = 3e9, nu = 0.3;
  const double K = E / (3 * (1 - 2 * nu)), G = E / (2 * (1 + nu)), c = std::sqrt((K + 4 * G / 3) / rho0), m = rho0 * dp * dp, dt = 0.25 * h / c;
  const double sig = 10.0 / (7.0 * M_PI * h * h), ih = 1 / h, f1 = sig / h, iWdp = 1.0 / (sig * Wc(dp / h)), alpha = 2, beta = 4, eps = 0.3;
  std::vector<double> X(N), Y(N), VX(N), VY(N), R(N, rho0), TXX(N, 0), TYY(N, 0), TXY(N, 0), TZZ(N, 0);
  std::vector<double> S((size_t)N * 7), B((size_t)N * 4), Bn((size_t)N * 4), F((size_t)N * 7);
  for (int j = 0; j < n; j++)
    for (int i = 0; i < n; i++) {
      const int k = j * n + i;
      X[k] = (i + 0.5) * dp, Y[k] = (j + 0.5) * dp, VX[k] = 1e-3 * std::sin(0.1 * j), VY[k] = 1e-3 * std::cos(0.13 * i);
      B[4 * k] = B[4 * k + 3] = 1, B[4 * k + 1] = B[4 * k + 2] = 0;
    }
  const bool       sym = a.mode == "symmetric";
  std::vector<int> off, nbr;
  BuildList(X, Y, rc + a.skin * dp, sym, off, nbr);
  std::vector<double> acc, L, M; /* symmetric mode: per-particle accumulators */
  if (sym) acc.resize((size_t)N * 3), L.resize((size_t)N * 4), M.resize((size_t)N * 4);
  *npair = 0;
  auto rhs = [&]() {
    for (int i = 0; i < N; i++) { /* sigma B / rho^2 and the artificial stress R (principal frame) */
      const double P = K * (R[i] / rho0 - 1), ir2 = 1 / (R[i] * R[i]);
      const double sxx = TXX[i] - P, syy = TYY[i] - P, sxy = TXY[i], *b = &B[4 * i];
      double      *s = &S[7 * i];
      s[0] = (sxx * b[0] + sxy * b[2]) * ir2, s[1] = (sxx * b[1] + sxy * b[3]) * ir2, s[2] = (sxy * b[0] + syy * b[2]) * ir2, s[3] = (sxy * b[1] + syy * b[3]) * ir2;
      const double am = 0.5 * (sxx + syy), dd = 0.5 * (sxx - syy), bb = std::sqrt(dd * dd + sxy * sxy), s1 = am + bb, s2 = am - bb;
      const double r1 = s1 > 0 ? -eps * s1 * ir2 : 0, r2 = s2 > 0 ? -eps * s2 * ir2 : 0, C = bb > 0 ? dd / bb : 1, Sn = bb > 0 ? sxy / bb : 0;
      s[4] = 0.5 * (r1 * (1 + C) + r2 * (1 - C)), s[5] = 0.5 * (r1 * (1 - C) + r2 * (1 + C)), s[6] = 0.5 * (r1 - r2) * Sn;
    }
    if (sym) std::fill(acc.begin(), acc.end(), 0.0), std::fill(L.begin(), L.end(), 0.0), std::fill(M.begin(), M.end(), 0.0);
    long pairs = 0;
    for (int i = 0; i < N; i++) {
      double ax = 0, ay = 0, dr = 0, l[4] = {0, 0, 0, 0}, mm[4] = {0, 0, 0, 0};
      const double *si = &S[7 * i];
      for (int k = off[i]; k < off[i + 1]; k++) {
        const int    j  = nbr[k];
        const double dx = X[i] - X[j], dy = Y[i] - Y[j], r2 = dx * dx + dy * dy;
        if (r2 >= rc * rc) continue;
        pairs++;
        const double dvx = VX[i] - VX[j], dvy = VY[i] - VY[j], vdx = dvx * dx + dvy * dy, rr = std::sqrt(r2), q = rr * ih, dWr = dWc(q) * f1 / rr;
        const double mu = h * std::min(vdx, 0.0) / (r2 + 0.01 * h * h), pi = 2 * (-alpha * c * mu + beta * mu * mu) / (R[i] + R[j]);
        double       fn = Wc(q) * sig * iWdp;
        fn *= fn, fn *= fn;
        const double *sj = &S[7 * j];
        const double  Txx = si[0] + sj[0] + (si[4] + sj[4]) * fn - pi, Txy = si[1] + sj[1] + (si[6] + sj[6]) * fn;
        const double  Tyx = si[2] + sj[2] + (si[6] + sj[6]) * fn, Tyy = si[3] + sj[3] + (si[5] + sj[5]) * fn - pi;
        const double  fx = m * (Txx * dx + Txy * dy) * dWr, fy = m * (Tyx * dx + Tyy * dy) * dWr, fr = m * vdx * dWr;
        const double  Vj = m / R[j];
        if (!sym) {
          ax += fx, ay += fy, dr += fr;
          l[0] -= Vj * dvx * dx * dWr, l[1] -= Vj * dvx * dy * dWr, l[2] -= Vj * dvy * dx * dWr, l[3] -= Vj * dvy * dy * dWr;
          mm[0] -= Vj * dx * dx * dWr, mm[1] -= Vj * dx * dy * dWr, mm[2] -= Vj * dy * dx * dWr, mm[3] -= Vj * dy * dy * dWr;
        } else {
          const double Vi = m / R[i];
          acc[3 * i] += fx, acc[3 * i + 1] += fy, acc[3 * i + 2] += fr, acc[3 * j] -= fx, acc[3 * j + 1] -= fy, acc[3 * j + 2] += fr;
          const double lx[4] = {dvx * dx * dWr, dvx * dy * dWr, dvy * dx * dWr, dvy * dy * dWr}, mx[4] = {dx * dx * dWr, dx * dy * dWr, dy * dx * dWr, dy * dy * dWr};
          for (int e = 0; e < 4; e++) L[4 * i + e] -= Vj * lx[e], L[4 * j + e] -= Vi * lx[e], M[4 * i + e] -= Vj * mx[e], M[4 * j + e] -= Vi * mx[e];
        }
      }
      if (!sym) {
        F[7 * i] = ax, F[7 * i + 1] = ay, F[7 * i + 2] = dr;
        const double det = mm[0] * mm[3] - mm[1] * mm[2];
        double       Mi[4] = {1, 0, 0, 1};
        if (det > 0.05) Mi[0] = mm[3] / det, Mi[1] = -mm[1] / det, Mi[2] = -mm[2] / det, Mi[3] = mm[0] / det;
        const double L0 = l[0] * Mi[0] + l[1] * Mi[2], L1 = l[0] * Mi[1] + l[1] * Mi[3], L2 = l[2] * Mi[0] + l[3] * Mi[2], L3 = l[2] * Mi[1] + l[3] * Mi[3];
        const double exx = L0, eyy = L3, exy = 0.5 * (L1 + L2), w = 0.5 * (L1 - L2), tr = (exx + eyy) / 3;
        F[7 * i + 3] = 2 * G * (exx - tr) + 2 * TXY[i] * w, F[7 * i + 4] = 2 * G * (eyy - tr) - 2 * TXY[i] * w;
        F[7 * i + 5] = 2 * G * exy + (TYY[i] - TXX[i]) * w, F[7 * i + 6] = -2 * G * tr;
        for (int e = 0; e < 4; e++) Bn[4 * i + e] = Mi[e];
      }
    }
    if (sym)
      for (int i = 0; i < N; i++) {
        const double *l = &L[4 * i], *mm = &M[4 * i], det = mm[0] * mm[3] - mm[1] * mm[2];
        double        Mi[4] = {1, 0, 0, 1};
        if (det > 0.05) Mi[0] = mm[3] / det, Mi[1] = -mm[1] / det, Mi[2] = -mm[2] / det, Mi[3] = mm[0] / det;
        const double L0 = l[0] * Mi[0] + l[1] * Mi[2], L1 = l[0] * Mi[1] + l[1] * Mi[3], L2 = l[2] * Mi[0] + l[3] * Mi[2], L3 = l[2] * Mi[1] + l[3] * Mi[3];
        const double exx = L0, eyy = L3, exy = 0.5 * (L1 + L2), w = 0.5 * (L1 - L2), tr = (exx + eyy) / 3;
        F[7 * i] = acc[3 * i], F[7 * i + 1] = acc[3 * i + 1], F[7 * i + 2] = acc[3 * i + 2];
        F[7 * i + 3] = 2 * G * (exx - tr) + 2 * TXY[i] * w, F[7 * i + 4] = 2 * G * (eyy - tr) - 2 * TXY[i] * w;
        F[7 * i + 5] = 2 * G * exy + (TYY[i] - TXX[i]) * w, F[7 * i + 6] = -2 * G * tr;
        for (int e = 0; e < 4; e++) Bn[4 * i + e] = Mi[e];
      }
    *npair += pairs;
  };
  rhs();
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < a.steps; s++) { /* kick-drift-kick: v, rho, tau half kick, drift, rhs, half kick */
    const double hdt = 0.5 * dt;
    for (int i = 0; i < N; i++) {
      const double *f = &F[7 * i];
      VX[i] += hdt * f[0], VY[i] += hdt * f[1], R[i] += hdt * f[2], TXX[i] += hdt * f[3], TYY[i] += hdt * f[4], TXY[i] += hdt * f[5], TZZ[i] += hdt * f[6];
      X[i] += dt * VX[i], Y[i] += dt * VY[i];
    }
    std::copy(Bn.begin(), Bn.end(), B.begin());
    rhs();
    for (int i = 0; i < N; i++) {
      const double *f = &F[7 * i];
      VX[i] += hdt * f[0], VY[i] += hdt * f[1], R[i] += hdt * f[2], TXX[i] += hdt * f[3], TYY[i] += hdt * f[4], TXY[i] += hdt * f[5], TZZ[i] += hdt * f[6];
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double       chk  = 0;
  for (int i = 0; i < N; i++) chk += VX[i] + TXX[i] * 1e-12;
  if (!std::isfinite(chk)) std::fprintf(stderr, "ceiling: the rock block became non-finite\n");
  *np = N;
  return wall;
}

/* still water, 2D; state x, y, vx, vy, rho (5 values, as Rift's) */
double Water(const Args &a, long *npair, int *np)
{
  const int    nx = a.nx, ny = a.ny, N = nx * ny;
  const double dp = 0.01, hfac = a.hdp > 0 ? a.hdp : 1.5, h = hfac * dp, rc = 2 * h, rho0 = 1000, g = 9.81, H = ny * dp, c0 = 10 * std::sqrt(2 * g * H);
  const double m = rho0 * dp * dp, dt = 0.25 * h / c0, sig = 10.0 / (7.0 * M_PI * h * h), ih = 1 / h, f1 = sig / h, alpha = 0.02, dcoef = 2 * 0.1 * h * c0, B0 = c0 * c0 * rho0 / 7;
  std::vector<double> X(N), Y(N), VX(N, 0), VY(N, 0), R(N), P(N), F((size_t)N * 3);
  for (int j = 0; j < ny; j++)
    for (int i = 0; i < nx; i++) {
      const int k = j * nx + i;
      X[k] = (i + 0.5) * dp, Y[k] = (j + 0.5) * dp, R[k] = rho0 * std::pow(1 + rho0 * g * (H - Y[k]) / B0, 1.0 / 7);
    }
  const bool       sym = a.mode == "symmetric";
  std::vector<int> off, nbr;
  BuildList(X, Y, rc + a.skin * dp, sym, off, nbr);
  *npair = 0;
  auto rhs = [&]() {
    for (int i = 0; i < N; i++) P[i] = B0 * (std::pow(R[i] / rho0, 7) - 1) / (R[i] * R[i]);
    if (sym) std::fill(F.begin(), F.end(), 0.0);
    long pairs = 0;
    for (int i = 0; i < N; i++) {
      double ax = 0, ay = -g, dr = 0;
      for (int k = off[i]; k < off[i + 1]; k++) {
        const int    j  = nbr[k];
        const double dx = X[i] - X[j], dy = Y[i] - Y[j], r2 = dx * dx + dy * dy;
        if (r2 >= rc * rc) continue;
        pairs++;
        const double dvx = VX[i] - VX[j], dvy = VY[i] - VY[j], vdx = dvx * dx + dvy * dy, rr = std::sqrt(r2), dWr = dWc(rr * ih) * f1 / rr, ie = 1 / (r2 + 0.01 * h * h);
        const double mu = h * std::min(vdx, 0.0) * ie, pi = 2 * (-alpha * c0 * mu) / (R[i] + R[j]), coef = m * (P[i] + P[j] + pi) * dWr;
        const double drr = m * vdx * dWr, ddif = dcoef * (m / R[j]) * (R[i] - R[j] - rho0 * (-g * dy) / (c0 * c0)) * r2 * dWr * ie;
        if (!sym) ax -= coef * dx, ay -= coef * dy, dr += drr + ddif;
        else {
          F[3 * i] -= coef * dx, F[3 * i + 1] -= coef * dy, F[3 * i + 2] += drr + ddif;
          F[3 * j] += coef * dx, F[3 * j + 1] += coef * dy, F[3 * j + 2] += drr - dcoef * (m / R[i]) * (R[i] - R[j] - rho0 * (-g * dy) / (c0 * c0)) * r2 * dWr * ie;
        }
      }
      if (!sym) F[3 * i] = ax, F[3 * i + 1] = ay, F[3 * i + 2] = dr;
      else F[3 * i + 1] -= g;
    }
    *npair += pairs;
  };
  rhs();
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < a.steps; s++) {
    const double hdt = 0.5 * dt;
    for (int i = 0; i < N; i++) VX[i] += hdt * F[3 * i], VY[i] += hdt * F[3 * i + 1], R[i] += hdt * F[3 * i + 2], X[i] += dt * VX[i], Y[i] += dt * VY[i];
    rhs();
    for (int i = 0; i < N; i++) VX[i] += hdt * F[3 * i], VY[i] += hdt * F[3 * i + 1], R[i] += hdt * F[3 * i + 2];
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  *np               = N;
  return wall;
}
} // namespace

int main(int argc, char **argv)
{
  Args a;
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string o = argv[k], v = argv[k + 1];
    if (o == "-phase") a.phase = v;
    else if (o == "-mode") a.mode = v;
    else if (o == "-n") a.n = std::atoi(v.c_str());
    else if (o == "-nx") a.nx = std::atoi(v.c_str());
    else if (o == "-ny") a.ny = std::atoi(v.c_str());
    else if (o == "-steps") a.steps = std::atoi(v.c_str());
    else if (o == "-hdp") a.hdp = std::atof(v.c_str());
    else if (o == "-skin") a.skin = std::atof(v.c_str());
    else {
      std::fprintf(stderr, "ceiling: unknown option %s (see the comment at the top of tests/bench/ceiling.cxx)\n", o.c_str());
      return 2;
    }
  }
  if ((a.phase != "rock" && a.phase != "water") || (a.mode != "gather" && a.mode != "symmetric") || a.steps < 1 || a.n < 4 || a.nx < 4 || a.ny < 4 || a.skin < 0) {
    std::fprintf(stderr, "ceiling: -phase rock|water, -mode gather|symmetric, -steps >= 1, sizes >= 4, -skin >= 0\n");
    return 2;
  }
  long   npair = 0;
  int    np    = 0;
  double wall  = a.phase == "rock" ? Rock(a, &npair, &np) : Water(a, &npair, &np);
  const double hdp = a.hdp > 0 ? a.hdp : (a.phase == "rock" ? 1.3 : 1.5);
  std::printf("CEILING phase=%s mode=%s hdp=%.3g particles=%d steps=%d pairs_per_particle=%.2f time=%.4f psps=%.4e\n", a.phase.c_str(), a.mode.c_str(), hdp, np, a.steps, (double)npair / ((double)np * (a.steps + 1)), wall, (double)np * a.steps / wall);
  return 0;
}
