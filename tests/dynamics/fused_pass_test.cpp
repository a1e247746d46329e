// The residual pass's Rayleigh form (issue #14 item 2, ADR 0006): with C = α·M + β·K + E (E a few
// entries), FusedMatrices evaluates M·(a + α·v) + K·(d + β·v) + E·v from (m, k) pairs of the lower
// triangle. Checked against the plain pass over all entries (M, C, K as given): equal to round-off;
// the block-wise predicted pass and the batched pass bitwise the single one; a damping that is no
// Rayleigh form (row-scaled, as the seed's element-wise damping) keeps the plain pass.
// The column panels of the all-entries pass (node blocks of a planar ANCF line with held lateral
// DOFs and dropper couplings): equal to Eigen's products to round-off, batched and predicted
// passes bitwise the single one.

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "ancat/simulation/fused_matrices.hpp"

namespace ancat {
namespace {

using linalg::SparseMatrix;

/// Symmetric banded matrices on one pattern: a mass-like M (small, positive diagonal) and a
/// stiffness-like K (large entries that cancel, as a beam's), n DOFs, half-bandwidth w.
struct Matrices {
  SparseMatrix mass, stiffness;
};

/// Random symmetric M and K entries, entry pair by entry pair.
class RandomEntries {
 public:
  explicit RandomEntries(unsigned seed) : random_(seed) {}
  /// M(i, j) = M(j, i) and K(i, j) = K(j, i): random, the diagonal's larger.
  void couple(Index i, Index j) {
    const double mv = i == j ? 1.0 + 0.1 * unit_(random_) : 0.05 * unit_(random_);
    const double kv = i == j ? 4.0e6 : 1.6e6 * unit_(random_);
    m_.emplace_back(i, j, mv);
    k_.emplace_back(i, j, kv);
    if (i != j) {
      m_.emplace_back(j, i, mv);
      k_.emplace_back(j, i, kv);
    }
  }
  /// The n × n matrices.
  Matrices matrices(Index n) const {
    Matrices out;
    out.mass.resize(n, n);
    out.stiffness.resize(n, n);
    out.mass.setFromTriplets(m_.begin(), m_.end());
    out.stiffness.setFromTriplets(k_.begin(), k_.end());
    out.mass.makeCompressed();
    out.stiffness.makeCompressed();
    return out;
  }

 private:
  std::mt19937_64 random_;
  std::uniform_real_distribution<double> unit_{-1.0, 1.0};
  std::vector<Eigen::Triplet<double>> m_, k_;
};

Matrices banded(Index n, Index w, unsigned seed) {
  RandomEntries entries(seed);
  for (Index j = 0; j < n; ++j)
    for (Index i = j; i < std::min(n, j + w + 1); ++i) entries.couple(i, j);
  return entries.matrices(n);
}

VectorX random_vector(Index n, double scale, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  VectorX x(n);
  for (Index i = 0; i < n; ++i) x(i) = scale * unit(random);
  return x;
}

/// M·a + C·v + K·d with Eigen's products, and the sum of the magnitudes of its terms (the scale of
/// its round-off).
void reference(const Matrices& mk, const SparseMatrix& damping, const VectorX& a, const VectorX& v, const VectorX& d,
               VectorX& out, VectorX& magnitude) {
  out = mk.mass * a + damping * v + mk.stiffness * d;
  const SparseMatrix am = mk.mass.cwiseAbs(), ac = damping.cwiseAbs(), ak = mk.stiffness.cwiseAbs();
  magnitude = am * a.cwiseAbs() + ac * v.cwiseAbs() + ak * d.cwiseAbs();
}

double worst_relative(const VectorX& x, const VectorX& reference, const VectorX& magnitude) {
  double worst = 0.0;
  for (Index i = 0; i < x.size(); ++i) worst = std::max(worst, std::abs(x(i) - reference(i)) / magnitude(i));
  return worst;
}

/// The pass of `fused` on random vectors (seeds from `seed` on) against reference(): the largest
/// error relative to the magnitude of its terms.
double pass_error(const simulation::FusedMatrices& fused, const Matrices& mk, const SparseMatrix& damping,
                  unsigned seed) {
  const Index n = mk.mass.cols();
  const VectorX a = random_vector(n, 3.0, seed), v = random_vector(n, 0.2, seed + 1),
                d = random_vector(n, 2e-3, seed + 2);
  VectorX expected, magnitude;
  reference(mk, damping, a, v, d, expected, magnitude);
  VectorX out = VectorX::Zero(n);
  fused.multiply_add(a, v, d, out);
  return worst_relative(out, expected, magnitude);
}

constexpr double kAlpha = 0.0125, kBeta = 1e-4;  // EN 50318:2018 Rayleigh values

/// The blends of a step from random (q₀, v₀, a₀) to its predictor (seeds from `seed` on), written
/// out as the integrator does, and the single pass on them (`single`); fails the test unless the
/// block-wise predicted pass gives bitwise the same.
struct Blends {
  VectorX a, v, d, single;
};
Blends expect_predicted_pass_is_single(const simulation::FusedMatrices& fused, Index n, unsigned seed, double am) {
  const VectorX q0 = random_vector(n, 1e-2, seed), v0 = random_vector(n, 0.3, seed + 1),
                a0 = random_vector(n, 5.0, seed + 2), q1 = random_vector(n, 1e-2, seed + 3),
                qs = random_vector(n, 1e-2, seed + 4);
  const double h = 1e-4, beta = 0.275625, gamma = 0.55, af = 0.05;
  const dynamics::Predictor predictor{h, h * h * (0.5 - beta), h * (1.0 - gamma), beta * h * h, gamma * h};
  Blends b{a0, VectorX(n), VectorX(n), VectorX::Zero(n)};
  for (Index i = 0; i < n; ++i) {
    if (am != 0.0) b.a(i) = dynamics::Predictor::blended_a(a0(i), am);
    b.v(i) = predictor.blended_v(v0(i), a0(i), af);
    b.d(i) = af * q0(i) + (1.0 - af) * q1(i) - qs(i);
  }
  fused.multiply_add(b.a, b.v, b.d, b.single);
  VectorX predicted = VectorX::Zero(n);
  fused.multiply_add_predicted({q0.data(), v0.data(), a0.data(), q1.data(), qs.data(), predictor, am, af}, predicted);
  for (Index i = 0; i < n; ++i)
    if (predicted(i) != b.single(i)) {
      ADD_FAILURE() << "predicted pass differs from the single pass at row " << i;
      break;
    }
  // The pass that computes the predictor's positions itself (q1 null) writes every one of them, as
  // the integrator computes them, and gives the single pass on the blends of those positions.
  VectorX q1p(n), single_p = VectorX::Zero(n), d_p(n), written = VectorX::Constant(n, -1e300);
  for (Index i = 0; i < n; ++i) {
    q1p(i) = predictor.q_base(q0(i), v0(i), a0(i)) + predictor.c_q * a0(i);
    d_p(i) = af * q0(i) + (1.0 - af) * q1p(i) - qs(i);
  }
  fused.multiply_add(b.a, b.v, d_p, single_p);
  VectorX predicting = VectorX::Zero(n);
  fused.multiply_add_predicted({q0.data(), v0.data(), a0.data(), nullptr, qs.data(), predictor, am, af, written.data()},
                               predicting);
  for (Index i = 0; i < n; ++i) {
    if (written(i) != q1p(i)) {
      ADD_FAILURE() << "predicted position " << i << " not written as the integrator's";
      break;
    }
    if (predicting(i) != single_p(i)) {
      ADD_FAILURE() << "predicting pass differs from the single pass at row " << i;
      break;
    }
  }
  return b;
}

/// A planar ANCF line's pattern: `nodes` nodes of six DOFs with the lateral two (1, 4) held (no
/// entries), neighbouring nodes coupled densely, and every seventh node's positions (0, 2) coupled
/// to a node half the line away (a dropper). M, K symmetric as in `banded`.
Matrices node_blocks(Index nodes, unsigned seed) {
  RandomEntries entries(seed);
  const auto couple = [&entries](Index i, Index j) { entries.couple(i, j); };
  const int active[4] = {0, 2, 3, 5};
  for (Index node = 0; node < nodes; ++node) {
    for (int x = 0; x < 4; ++x)
      for (int y = x; y < 4; ++y) couple(6 * node + active[x], 6 * node + active[y]);
    if (node + 1 < nodes)
      for (int x = 0; x < 4; ++x)
        for (int y = 0; y < 4; ++y) couple(6 * node + active[x], 6 * (node + 1) + active[y]);
    if (node % 7 == 3 && node + nodes / 2 < nodes)
      for (const int x : {0, 2})
        for (const int y : {0, 2}) couple(6 * node + x, 6 * (node + nodes / 2) + y);
  }
  return entries.matrices(6 * nodes);
}

/// Element-wise damping as the seed's spatial model gives it: each row scaled by its own α, β.
SparseMatrix row_scaled_damping(const Matrices& mk) {
  const Index n = mk.mass.cols();
  VectorX alpha(n), beta(n);
  for (Index i = 0; i < n; ++i) {
    alpha(i) = kAlpha * (1.0 + 0.5 * std::sin(0.05 * static_cast<double>(i)));
    beta(i) = kBeta * (1.0 + 0.3 * std::cos(0.03 * static_cast<double>(i)));
  }
  return alpha.asDiagonal() * mk.mass + beta.asDiagonal() * mk.stiffness;
}

TEST(FusedPassRayleighForm, EqualsTheAssembledDampingToRoundOffWithTheMissingEntriesAddedOnTheirOwn) {
  const Index n = 900;
  const Matrices mk = banded(n, 6, 1);
  SparseMatrix damping = kAlpha * mk.mass + kBeta * mk.stiffness;
  // A few entries that are no Rayleigh combination (as the droppers' damping from their full tangent).
  int changed = 0;
  for (Index col = 0; col < n; col += 97)
    for (SparseMatrix::InnerIterator it(damping, col); it; ++it) {
      it.valueRef() += 3.0 * (it.row() == col ? 1.0 : 0.5);
      ++changed;
    }
  const simulation::FusedMatrices fused(mk.mass, damping, &mk.stiffness);
  ASSERT_TRUE(fused.rayleigh_form());
  EXPECT_FALSE(fused.symmetric());  // the changed entries are not mirrored: C is not symmetric
  EXPECT_EQ(fused.rayleigh_extra_entries(), static_cast<std::size_t>(changed));
  EXPECT_LT(pass_error(fused, mk, damping, 2), 1e-14);
  // The plain form of the same matrices (all entries): the same to round-off.
  const simulation::FusedMatrices plain(mk.mass, damping, &mk.stiffness, true, false);
  ASSERT_FALSE(plain.rayleigh_form());
  EXPECT_LT(pass_error(plain, mk, damping, 2), 1e-14);
}

TEST(FusedPassRayleighForm, PredictedAndBatchedPassesAreBitwiseTheSinglePass) {
  const Index n = 1300;  // several blocks of 256 columns
  const Matrices mk = banded(n, 9, 5);
  const SparseMatrix damping = kAlpha * mk.mass + kBeta * mk.stiffness;
  const simulation::FusedMatrices fused(mk.mass, damping, &mk.stiffness);
  ASSERT_TRUE(fused.rayleigh_form());
  // The blends of a step from (q0, v0, a0) to its predictor, written out as the integrator does.
  const Blends b = expect_predicted_pass_is_single(fused, n, 6, 0.0);
  const VectorX &a = b.a, &v = b.v, &d = b.d, &single = b.single;
  // A batch of three sets, the middle one the set above.
  const VectorX a2 = random_vector(n, 2.0, 11), v2 = random_vector(n, 0.1, 12), d2 = random_vector(n, 1e-3, 13);
  VectorX out0 = VectorX::Zero(n), out1 = VectorX::Zero(n), out2 = VectorX::Zero(n);
  fused.multiply_add_many({&a2, &a, &a2}, {&v2, &v, &v2}, {&d2, &d, &d2}, {&out0, &out1, &out2});
  VectorX alone = VectorX::Zero(n);
  fused.multiply_add(a2, v2, d2, alone);
  for (Index i = 0; i < n; ++i) {
    ASSERT_EQ(out1(i), single(i)) << "row " << i;
    ASSERT_EQ(out0(i), alone(i)) << "row " << i;
    ASSERT_EQ(out2(i), alone(i)) << "row " << i;
  }
}

TEST(FusedPassRayleighForm, RowScaledDampingKeepsThePlainPass) {
  // The seed's element-wise damping scales each node's rows by its own α, β: no single α, β fits.
  const Index n = 600;
  const Matrices mk = banded(n, 6, 14);
  VectorX alpha(n), beta(n);
  for (Index i = 0; i < n; ++i) {
    alpha(i) = kAlpha * (1.0 + 0.5 * std::sin(0.05 * static_cast<double>(i)));
    beta(i) = kBeta * (1.0 + 0.3 * std::cos(0.03 * static_cast<double>(i)));
  }
  const SparseMatrix damping = alpha.asDiagonal() * mk.mass + beta.asDiagonal() * mk.stiffness;
  const simulation::FusedMatrices fused(mk.mass, damping, &mk.stiffness);
  EXPECT_FALSE(fused.rayleigh_form());
  EXPECT_FALSE(fused.symmetric());
  EXPECT_LT(pass_error(fused, mk, damping, 15), 1e-14);
}

TEST(FusedPassRayleighForm, MixedPrecisionNeedsThePlainForm) {
  const Matrices mk = banded(200, 4, 18);
  const SparseMatrix damping = kAlpha * mk.mass + kBeta * mk.stiffness;
  simulation::FusedMatrices fused(mk.mass, damping, &mk.stiffness);
  ASSERT_TRUE(fused.rayleigh_form());
  EXPECT_THROW(fused.use_single_precision(true), std::logic_error);
  simulation::FusedMatrices plain(mk.mass, damping, &mk.stiffness, true, false);
  plain.use_single_precision(true);
  EXPECT_TRUE(plain.single_precision());
}

TEST(FusedPassColumnPanels, EqualTheAssembledProductsToRoundOff) {
  const Matrices mk = node_blocks(400, 21);
  const SparseMatrix damping = row_scaled_damping(mk);
  simulation::FusedMatrices fused(mk.mass, damping, &mk.stiffness);
  ASSERT_FALSE(fused.rayleigh_form());
  ASSERT_FALSE(fused.symmetric());
  ASSERT_TRUE(fused.panels());
  EXPECT_LT(pass_error(fused, mk, damping, 22), 1e-14);
  fused.use_panels(false);  // the pass by columns (its values restored from the panels): the same to round-off
  ASSERT_FALSE(fused.panels());
  EXPECT_LT(pass_error(fused, mk, damping, 22), 1e-14);
  fused.use_panels(true);  // and back: entry for entry what the constructor built
  EXPECT_TRUE(fused == simulation::FusedMatrices(mk.mass, damping, &mk.stiffness));
  // Without K (the nonlinear formulation's M·a + C·v): d is not read.
  const simulation::FusedMatrices no_stiffness(mk.mass, damping, nullptr);
  ASSERT_TRUE(no_stiffness.panels());
  const Index n = mk.mass.cols();
  const VectorX a = random_vector(n, 3.0, 23), v = random_vector(n, 0.2, 24);
  VectorX out = VectorX::Zero(n), unused;
  no_stiffness.multiply_add(a, v, unused, out);
  const VectorX expected = mk.mass * a + damping * v;
  const VectorX magnitude = mk.mass.cwiseAbs() * a.cwiseAbs() + damping.cwiseAbs() * v.cwiseAbs();
  EXPECT_LT(worst_relative(out, expected, magnitude), 1e-14);
  // Mixed precision: panels of M and C rounded to float (the diagonal too), K in double; by
  // columns (the diagonal in double) alike. No way back to double: its values are gone.
  simulation::FusedMatrices mixed(mk.mass, damping, &mk.stiffness, true, false);
  mixed.use_single_precision(true);
  EXPECT_TRUE(mixed.panels());
  EXPECT_TRUE(mixed.single_precision());
  const double mixed_error = pass_error(mixed, mk, damping, 22);  // M and C rounded to float
  EXPECT_GT(mixed_error, 1e-12);
  EXPECT_LT(mixed_error, 1e-6);
  mixed.use_panels(false);  // the rounded values by columns, restored from the panels
  EXPECT_FALSE(mixed.panels());
  const double columns_error = pass_error(mixed, mk, damping, 22);
  EXPECT_GT(columns_error, 1e-12);
  EXPECT_LT(columns_error, 1e-6);
  mixed.use_panels(true);
  EXPECT_EQ(pass_error(mixed, mk, damping, 22), mixed_error);
  EXPECT_THROW(mixed.use_single_precision(false), std::logic_error);
  // K rounded too would be ~1e-7 of the largest bending term: the stiffness stays exact, so the
  // pass with M = C = 0 is K·d to round-off.
  const SparseMatrix zero = 0.0 * mk.mass;
  simulation::FusedMatrices stiffness_only(zero, zero, &mk.stiffness, false, false);
  stiffness_only.use_single_precision(true);
  ASSERT_TRUE(stiffness_only.panels());
  const Index m = mk.mass.cols();
  const VectorX d = random_vector(m, 1e-3, 25), none = VectorX::Zero(m);
  VectorX kd = VectorX::Zero(m);
  stiffness_only.multiply_add(none, none, d, kd);
  EXPECT_LT(worst_relative(kd, mk.stiffness * d, mk.stiffness.cwiseAbs() * d.cwiseAbs()), 1e-14);
}

void expect_predicted_and_batched_passes_bitwise(const simulation::FusedMatrices& fused, const Matrices& mk);

TEST(FusedPassColumnPanels, PredictedAndBatchedPassesAreBitwiseTheSinglePass) {
  const Matrices mk = node_blocks(500, 31);  // 2000 moving columns: several blocks
  const SparseMatrix damping = row_scaled_damping(mk);
  const simulation::FusedMatrices fused(mk.mass, damping, &mk.stiffness);
  ASSERT_TRUE(fused.panels());
  expect_predicted_and_batched_passes_bitwise(fused, mk);
  simulation::FusedMatrices mixed(mk.mass, damping, &mk.stiffness, true, false);  // the mixed panels' kernels
  mixed.use_single_precision(true);
  ASSERT_TRUE(mixed.panels());
  expect_predicted_and_batched_passes_bitwise(mixed, mk);
}

void expect_predicted_and_batched_passes_bitwise(const simulation::FusedMatrices& fused, const Matrices& mk) {
  const Index n = mk.mass.cols();
  const Blends b = expect_predicted_pass_is_single(fused, n, 32, 0.1);
  const VectorX &a = b.a, &v = b.v, &d = b.d, &single = b.single;
  // A batch of six sets (kernels of four and two), the set above third and sixth.
  std::vector<VectorX> as, vs, ds;
  for (unsigned r = 0; r < 6; ++r) {
    const bool same = r == 2 || r == 5;
    as.push_back(same ? a : random_vector(n, 2.0, 40 + 3 * r));
    vs.push_back(same ? v : random_vector(n, 0.1, 41 + 3 * r));
    ds.push_back(same ? d : random_vector(n, 1e-3, 42 + 3 * r));
  }
  std::vector<VectorX> outs(6, VectorX::Zero(n));
  std::vector<const VectorX*> pa, pv, pd;
  std::vector<VectorX*> po;
  for (std::size_t r = 0; r < 6; ++r) {
    pa.push_back(&as[r]);
    pv.push_back(&vs[r]);
    pd.push_back(&ds[r]);
    po.push_back(&outs[r]);
  }
  fused.multiply_add_many(pa, pv, pd, po);
  for (std::size_t r = 0; r < 6; ++r) {
    VectorX alone = VectorX::Zero(n);
    fused.multiply_add(as[r], vs[r], ds[r], alone);
    for (Index i = 0; i < n; ++i) ASSERT_EQ(outs[r](i), alone(i)) << "set " << r << ", row " << i;
  }
  for (Index i = 0; i < n; ++i) ASSERT_EQ(outs[2](i), single(i)) << "row " << i;
}

}  // namespace
}  // namespace ancat
