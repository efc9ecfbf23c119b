// A fixed CPU workload for bench/case_wall.sh: the VM this project is measured on runs the same
// work up to ~1.75x slower from one minute to the next, whatever its own load (docs/performance.md
// "Session 15"). Timed beside a build, this kernel tells which state a measurement was taken in:
// it never changes with seatsim's code. The work is a 29 x 29 dense Cholesky factorisation and
// solve (the occupant's mass-matrix size), 6000 times, with a sine and an arctangent per round:
// double-precision arithmetic and libm, in cache, as a time step is. ~40 ms in the VM's fastest
// state. The result is printed so that nothing is optimised away.
#include <cmath>
#include <cstdio>

int main() {
  constexpr int n = 29;
  static double a0[n][n], a[n][n], b[n];
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a0[i][j] = (i == j ? n + 1.0 : 0.0) + 1.0 / (1.0 + i + j);  // SPD
  double acc = 0.0;
  for (int rep = 0; rep < 6000; ++rep) {
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) a[i][j] = a0[i][j];
      b[i] = std::sin(0.01 * (i + rep));
    }
    for (int k = 0; k < n; ++k) {  // A = L L^T, L in the lower triangle
      a[k][k] = std::sqrt(a[k][k]);
      for (int i = k + 1; i < n; ++i) a[i][k] /= a[k][k];
      for (int j = k + 1; j < n; ++j)
        for (int i = j; i < n; ++i) a[i][j] -= a[i][k] * a[j][k];
    }
    for (int i = 0; i < n; ++i) {  // L y = b, then L^T x = y
      for (int k = 0; k < i; ++k) b[i] -= a[i][k] * b[k];
      b[i] /= a[i][i];
    }
    for (int i = n - 1; i >= 0; --i) {
      for (int k = i + 1; k < n; ++k) b[i] -= a[k][i] * b[k];
      b[i] /= a[i][i];
    }
    acc += std::atan2(b[0], b[n - 1]);
  }
  std::printf("%.17g\n", acc);
}
