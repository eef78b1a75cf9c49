#pragma once
// The eliminated Stephenson II synthesis equation for one task position, written once as a template over
// the scalar (std::complex<double> or homotopy::ComplexDD) and shared by the synthesis system, the
// position analysis and the tests. With A = 0, B = 1 (docs/equations.md §2, correcting the paper's eq. 38-41):
//   a = G - C, c = H - C, f = G - D, g = H - F,
//   b_j = -1 + Q_j C - S_j (D - 1), d_j = -1 + Q_j C - S_j (F - 1),     (paper eq. 39)
//   p_j = f fb - a ab - b_j bb_j,   q_j = g gb - c cb - d_j db_j,
//   Delta_j = a bb_j cb d_j - ab b_j c db_j,
//   N_j = p_j cb d_j - q_j ab b_j,  Nb_j = q_j a bb_j - p_j c db_j,
//   E_j = N_j Nb_j - Delta_j^2,  with R_j = N_j / Delta_j and Rb_j = Nb_j / Delta_j.
// The barred quantities use the barred unknowns and parameters (Cb, Qb_j, ...), independent of the others.

namespace sixbar::mechanism {

// Index of each unknown in x = [C, D, F, G, H, Cb, Db, Fb, Gb, Hb].
enum UnknownIndex { kC = 0, kD, kF, kG, kH, kCb, kDb, kFb, kGb, kHb };

template <class T>
struct EquationParts {
  T a, c, f, g, ab, cb, fb, gb;  // link vectors (paper eq. 39)
  T b, d, bb, db;                // loop vectors of position j
  T p, q;                        // right-hand sides of docs/equations.md §2
  T Delta, N, Nb;                // R_j = N / Delta, Rb_j = Nb / Delta
  T E;
};

// The parts of E_j at unknowns x (10 values) and the position's Q, S, Qb, Sb.
template <class T>
EquationParts<T> equation_parts(const T* x, const T& Q, const T& S, const T& Qb, const T& Sb) {
  const T one(1.0);
  EquationParts<T> e;
  e.a = x[kG] - x[kC];
  e.c = x[kH] - x[kC];
  e.f = x[kG] - x[kD];
  e.g = x[kH] - x[kF];
  e.ab = x[kGb] - x[kCb];
  e.cb = x[kHb] - x[kCb];
  e.fb = x[kGb] - x[kDb];
  e.gb = x[kHb] - x[kFb];
  const T QC = Q * x[kC], QCb = Qb * x[kCb];
  e.b = QC - one - S * (x[kD] - one);  // paper eq. 39 with A = 0, B = 1
  e.d = QC - one - S * (x[kF] - one);
  e.bb = QCb - one - Sb * (x[kDb] - one);
  e.db = QCb - one - Sb * (x[kFb] - one);
  e.p = e.f * e.fb - e.a * e.ab - e.b * e.bb;  // docs/equations.md §2
  e.q = e.g * e.gb - e.c * e.cb - e.d * e.db;
  e.Delta = e.a * e.bb * e.cb * e.d - e.ab * e.b * e.c * e.db;
  e.N = e.p * e.cb * e.d - e.q * e.ab * e.b;
  e.Nb = e.q * e.a * e.bb - e.p * e.c * e.db;
  e.E = e.N * e.Nb - e.Delta * e.Delta;
  return e;
}

// E_j and, when dx / dp are non-null, dE_j/dx (10 values) and dE_j/d(Q, S, Qb, Sb) (4 values), by reverse
// accumulation through the parts above: about 120 complex multiplications in all.
template <class T>
T stephenson_equation(const T* x, const T& Q, const T& S, const T& Qb, const T& Sb, T* dx, T* dp) {
  const EquationParts<T> e = equation_parts(x, Q, S, Qb, Sb);
  if (!dx && !dp) return e.E;
  const T one(1.0);
  // Adjoints of E = N Nb - Delta^2.
  const T wN = e.Nb, wNb = e.N, wD = -(e.Delta + e.Delta);
  const T Ep = wN * e.cb * e.d - wNb * e.c * e.db;
  const T Eq = wNb * e.a * e.bb - wN * e.ab * e.b;
  const T Ea = wD * e.bb * e.cb * e.d + wNb * e.q * e.bb - Ep * e.ab;
  const T Eab = -(wD * e.b * e.c * e.db + wN * e.q * e.b + Ep * e.a);
  const T Ec = -(wD * e.ab * e.b * e.db + wNb * e.p * e.db + Eq * e.cb);
  const T Ecb = wD * e.a * e.bb * e.d + wN * e.p * e.d - Eq * e.c;
  const T Eb = -(wD * e.ab * e.c * e.db + wN * e.q * e.ab + Ep * e.bb);
  const T Ebb = wD * e.a * e.cb * e.d + wNb * e.q * e.a - Ep * e.b;
  const T Ed = wD * e.a * e.bb * e.cb + wN * e.p * e.cb - Eq * e.db;
  const T Edb = -(wD * e.ab * e.b * e.c + wNb * e.p * e.c + Eq * e.d);
  const T Ef = Ep * e.fb, Efb = Ep * e.f, Eg = Eq * e.gb, Egb = Eq * e.g;
  if (dx) {
    dx[kC] = Q * (Eb + Ed) - Ea - Ec;
    dx[kD] = -(Ef + S * Eb);
    dx[kF] = -(Eg + S * Ed);
    dx[kG] = Ea + Ef;
    dx[kH] = Ec + Eg;
    dx[kCb] = Qb * (Ebb + Edb) - Eab - Ecb;
    dx[kDb] = -(Efb + Sb * Ebb);
    dx[kFb] = -(Egb + Sb * Edb);
    dx[kGb] = Eab + Efb;
    dx[kHb] = Ecb + Egb;
  }
  if (dp) {
    dp[0] = x[kC] * (Eb + Ed);                                        // dE/dQ
    dp[1] = -((x[kD] - one) * Eb + (x[kF] - one) * Ed);               // dE/dS
    dp[2] = x[kCb] * (Ebb + Edb);                                     // dE/dQb
    dp[3] = -((x[kDb] - one) * Ebb + (x[kFb] - one) * Edb);           // dE/dSb
  }
  return e.E;
}

}  // namespace sixbar::mechanism
