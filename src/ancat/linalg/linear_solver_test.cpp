#include "ancat/linalg/linear_solver.hpp"

#include <random>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "ancat/linalg/banded_solvers.hpp"
#include "ancat/linalg/skyline_cholesky.hpp"
#include "ancat/linalg/skyline_lu.hpp"

namespace ancat::linalg {
namespace {

/// Random banded matrix: SPD (diagonally dominant, symmetric) or general (non-symmetric).
SparseMatrix random_banded(Index n, Index half_band, bool symmetric, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Eigen::Triplet<double, int>> entries;
  for (Index i = 0; i < n; ++i) {
    entries.emplace_back(static_cast<int>(i), static_cast<int>(i),
                         4.0 * static_cast<double>(half_band) + 1.0);
    for (Index j = std::max<Index>(0, i - half_band); j < i; ++j) {
      const double value = unit(generator);
      entries.emplace_back(static_cast<int>(i), static_cast<int>(j), value);
      entries.emplace_back(static_cast<int>(j), static_cast<int>(i), symmetric ? value : unit(generator));
    }
  }
  SparseMatrix matrix(n, n);
  matrix.setFromTriplets(entries.begin(), entries.end());
  matrix.makeCompressed();
  return matrix;
}

struct Case {
  SolverKind kind;
  MatrixSymmetry symmetry;
};

class LinearSolverTest : public ::testing::TestWithParam<Case> {};

TEST_P(LinearSolverTest, SolvesToRoundOffAndRefactorises) {
  const Case c = GetParam();
  const bool symmetric = c.symmetry == MatrixSymmetry::symmetric_positive_definite;
  SparseMatrix matrix = random_banded(300, 7, symmetric, 3);
  auto solver = make_linear_solver(c.kind, c.symmetry);
  ASSERT_EQ(solver->analyze(matrix), SolverStatus::success);
  for (int round = 0; round < 2; ++round) {
    ASSERT_EQ(solver->factorize(matrix), SolverStatus::success) << solver->name();
    const VectorX expected = VectorX::LinSpaced(matrix.rows(), -1.0, 2.0);
    const VectorX rhs = matrix * expected;
    VectorX solution;
    ASSERT_EQ(solver->solve(rhs, solution), SolverStatus::success);
    EXPECT_LT((solution - expected).cwiseAbs().maxCoeff(), 1e-12) << solver->name();
    // New values on the same pattern: factorise again without a new analysis.
    matrix *= 2.0;
  }
}

TEST_P(LinearSolverTest, BlockSolveIsBitwiseTheSingleSolves) {
  // k right-hand sides at once (batched runs): every column exactly as solve() gives it, for block
  // widths below, at and above the kernel's chunk (kBlockWidth = 8) — chunks of 8, 4 and 2, other
  // widths padded — with a variable envelope.
  const Case c = GetParam();
  const bool symmetric = c.symmetry == MatrixSymmetry::symmetric_positive_definite;
  const SparseMatrix matrix = random_banded(257, 9, symmetric, 5);
  auto solver = make_linear_solver(c.kind, c.symmetry);
  ASSERT_EQ(solver->analyze(matrix), SolverStatus::success);
  ASSERT_EQ(solver->factorize(matrix), SolverStatus::success);
  const Index n = matrix.rows();
  std::mt19937 generator(8);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (Index k : {1, 2, 3, 6, 8, 10, 11}) {
    std::vector<double> block(static_cast<std::size_t>(n * k));
    for (double& value : block) value = unit(generator);
    std::vector<VectorX> expected(static_cast<std::size_t>(k));
    for (Index r = 0; r < k; ++r) {
      VectorX rhs(n);
      for (Index i = 0; i < n; ++i) rhs(i) = block[static_cast<std::size_t>(i * k + r)];
      ASSERT_EQ(solver->solve(rhs, expected[static_cast<std::size_t>(r)]), SolverStatus::success);
    }
    ASSERT_EQ(solver->solve_block(block.data(), n, k), SolverStatus::success) << solver->name();
    for (Index r = 0; r < k; ++r)
      for (Index i = 0; i < n; ++i)
        ASSERT_EQ(block[static_cast<std::size_t>(i * k + r)], expected[static_cast<std::size_t>(r)](i))
            << solver->name() << " k = " << k << " column " << r << " row " << i;
  }
}

TEST(EnvelopeLocalSolve, IsTheFullSolveOnItsWindowAndNegligibleOutside) {
  // The Woodbury columns A⁻¹·e_j (and A⁻¹·b for a dropper's few entries) on the window of their
  // significant entries: inside it as the full solve to round-off of the column's largest entry,
  // outside it every entry of the full solve below 1e-15 of it — and the window a small part of
  // the matrix (the solve's cost). Cholesky and LU, double and single-precision factors.
  const Index n = 3000;
  for (const bool symmetric : {true, false})
    for (const FactorPrecision precision : {FactorPrecision::double_precision, FactorPrecision::single_precision}) {
      const SparseMatrix matrix = random_banded(n, 9, symmetric, 7);
      auto solver = make_linear_solver(symmetric ? SolverKind::skyline_cholesky : SolverKind::skyline_lu,
                                       symmetric ? MatrixSymmetry::symmetric_positive_definite : MatrixSymmetry::general);
      ASSERT_TRUE(solver->set_factor_precision(precision));
      LocalSolution local;
      EXPECT_FALSE(solver->solve_local({{5, 1.0}}, 1e-17, local));  // not factorised yet
      ASSERT_EQ(solver->analyze(matrix), SolverStatus::success);
      ASSERT_EQ(solver->factorize(matrix), SolverStatus::success);
      const std::vector<std::vector<std::pair<Index, double>>> cases = {
          {{0, 1.0}}, {{1500, 1.0}}, {{n - 1, 1.0}}, {{700, 0.3}, {703, -1.2}, {709, 0.5}}};
      for (const auto& b : cases) {
        VectorX rhs = VectorX::Zero(n), full;
        for (const auto& [i, value] : b) rhs(i) = value;
        ASSERT_EQ(solver->solve(rhs, full), SolverStatus::success);
        ASSERT_TRUE(solver->solve_local(b, 1e-17, local)) << solver->name();
        const double peak = full.cwiseAbs().maxCoeff();
        const auto width = static_cast<Index>(local.values.size());
        EXPECT_GT(width, 0);
        EXPECT_LT(width, n / 5) << solver->name() << ": the window is no local solve";
        for (Index i = 0; i < n; ++i) {
          const Index k = i - local.begin;
          if (k >= 0 && k < width)
            EXPECT_LE(std::abs(local.values[static_cast<std::size_t>(k)] - full(i)), 1e-15 * peak)
                << solver->name() << " row " << i;
          else
            EXPECT_LE(std::abs(full(i)), 1e-15 * peak) << solver->name() << " row " << i << " outside the window";
        }
      }
      // The solver's scratch is clean again: the first case once more gives the same window.
      LocalSolution again;
      ASSERT_TRUE(solver->solve_local(cases[0], 1e-17, again));
      ASSERT_TRUE(solver->solve_local(cases[0], 1e-17, local));
      EXPECT_EQ(again.begin, local.begin);
      EXPECT_EQ(again.values, local.values);
      EXPECT_FALSE(solver->solve_local({{n, 1.0}}, 1e-17, local));  // outside the matrix
    }
  // Other solvers have none (the caller solves in full).
  auto banded = make_linear_solver(SolverKind::banded_cholesky, MatrixSymmetry::symmetric_positive_definite);
  const SparseMatrix small = random_banded(50, 3, true, 9);
  banded->analyze(small);
  banded->factorize(small);
  LocalSolution local;
  EXPECT_FALSE(banded->solve_local({{3, 1.0}}, 1e-17, local));
}

TEST(SinglePrecisionFactor, SolvesToFloatAccuracyAndBlocksAreBitwise) {
  // Mixed precision (issue #14 item 2): the envelope factors stored in float solve to a relative
  // error of a few float epsilons (not to double accuracy: the storage is really single), and the
  // block solve is bitwise the single solves with the same stored factor.
  for (const bool symmetric : {true, false}) {
    const SparseMatrix matrix = random_banded(257, 9, symmetric, 5);
    auto solver = make_linear_solver(symmetric ? SolverKind::skyline_cholesky : SolverKind::skyline_lu,
                                     symmetric ? MatrixSymmetry::symmetric_positive_definite : MatrixSymmetry::general);
    ASSERT_TRUE(solver->set_factor_precision(FactorPrecision::single_precision));
    ASSERT_EQ(solver->analyze(matrix), SolverStatus::success);
    ASSERT_EQ(solver->factorize(matrix), SolverStatus::success);
    const Index n = matrix.rows();
    std::mt19937 generator(3);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    VectorX exact(n), x;
    for (Index i = 0; i < n; ++i) exact(i) = unit(generator);
    const VectorX rhs = matrix * exact;
    ASSERT_EQ(solver->solve(rhs, x), SolverStatus::success);
    const double error = (x - exact).norm() / exact.norm();
    EXPECT_LT(error, 1e-5) << solver->name();
    EXPECT_GT(error, 1e-12) << solver->name() << ": the factor is not stored in single precision";
    const Index k = 5;
    std::vector<double> block(static_cast<std::size_t>(n * k));
    for (double& value : block) value = unit(generator);
    std::vector<VectorX> expected(static_cast<std::size_t>(k));
    for (Index r = 0; r < k; ++r) {
      VectorX column(n);
      for (Index i = 0; i < n; ++i) column(i) = block[static_cast<std::size_t>(i * k + r)];
      ASSERT_EQ(solver->solve(column, expected[static_cast<std::size_t>(r)]), SolverStatus::success);
    }
    ASSERT_EQ(solver->solve_block(block.data(), n, k), SolverStatus::success);
    for (Index r = 0; r < k; ++r)
      for (Index i = 0; i < n; ++i)
        ASSERT_EQ(block[static_cast<std::size_t>(i * k + r)], expected[static_cast<std::size_t>(r)](i)) << solver->name();
    // Back to double: the next factorisation solves to double accuracy again.
    ASSERT_TRUE(solver->set_factor_precision(FactorPrecision::double_precision));
    ASSERT_EQ(solver->factorize(matrix), SolverStatus::success);
    ASSERT_EQ(solver->solve(rhs, x), SolverStatus::success);
    EXPECT_LT((x - exact).norm() / exact.norm(), 1e-12) << solver->name();
  }
  // The other kinds have no single-precision storage and say so.
  auto banded = make_linear_solver(SolverKind::banded_cholesky, MatrixSymmetry::symmetric_positive_definite);
  EXPECT_FALSE(banded->set_factor_precision(FactorPrecision::single_precision));
  EXPECT_TRUE(banded->set_factor_precision(FactorPrecision::double_precision));
}

INSTANTIATE_TEST_SUITE_P(
    Kinds, LinearSolverTest,
    ::testing::Values(Case{SolverKind::banded_cholesky, MatrixSymmetry::symmetric_positive_definite},
                      Case{SolverKind::skyline_cholesky, MatrixSymmetry::symmetric_positive_definite},
                      Case{SolverKind::skyline_lu, MatrixSymmetry::general},
                      Case{SolverKind::sparse_ldlt, MatrixSymmetry::symmetric_positive_definite},
                      Case{SolverKind::banded_lu, MatrixSymmetry::symmetric_positive_definite},
                      Case{SolverKind::banded_lu, MatrixSymmetry::general},
                      Case{SolverKind::sparse_lu, MatrixSymmetry::general},
                      Case{SolverKind::automatic, MatrixSymmetry::general},
                      Case{SolverKind::automatic, MatrixSymmetry::symmetric_positive_definite}));

TEST(SkylineCholesky, VariableProfileMatchesDenseCholesky) {
  // Rows of random widths 0..12 (the envelope, not a band), SPD by diagonal dominance.
  const Index n = 200;
  std::mt19937 generator(11);
  std::uniform_int_distribution<int> width(0, 12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (Index i = 0; i < n; ++i)
    for (Index j = std::max<Index>(0, i - width(generator)); j < i; ++j)
      dense(i, j) = dense(j, i) = unit(generator);
  for (Index i = 0; i < n; ++i) dense(i, i) = dense.row(i).cwiseAbs().sum() + 1.0;
  const SparseMatrix matrix = dense.sparseView();
  SkylineCholeskySolver solver;
  ASSERT_EQ(solver.analyze(matrix), SolverStatus::success);
  ASSERT_EQ(solver.factorize(matrix), SolverStatus::success);
  EXPECT_LT(solver.envelope_size(), n * 13);
  const VectorX rhs = VectorX::LinSpaced(n, 1.0, -3.0);
  VectorX solution;
  ASSERT_EQ(solver.solve(rhs, solution), SolverStatus::success);
  const VectorX expected = dense.llt().solve(rhs);
  EXPECT_LT((solution - expected).cwiseAbs().maxCoeff(), 1e-13);
  // An indefinite matrix is reported, not factorised.
  dense(n / 2, n / 2) = -1.0;
  const SparseMatrix indefinite = dense.sparseView();
  ASSERT_EQ(solver.analyze(indefinite), SolverStatus::success);
  EXPECT_EQ(solver.factorize(indefinite), SolverStatus::not_positive_definite);
  EXPECT_EQ(solver.solve(rhs, solution), SolverStatus::not_analyzed);
}

TEST(SkylineLu, VariableProfileNonSymmetricMatchesDenseLu) {
  // Symmetric pattern with rows of random widths, non-symmetric values, positive definite
  // symmetric part (diagonal dominance).
  const Index n = 150;
  std::mt19937 generator(12);
  std::uniform_int_distribution<int> width(0, 10);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (Index i = 0; i < n; ++i)
    for (Index j = std::max<Index>(0, i - width(generator)); j < i; ++j) {
      dense(i, j) = unit(generator);
      dense(j, i) = unit(generator);
    }
  for (Index i = 0; i < n; ++i)
    dense(i, i) = dense.row(i).cwiseAbs().sum() + dense.col(i).cwiseAbs().sum() + 1.0;
  const SparseMatrix matrix = dense.sparseView();
  SkylineLuSolver solver;
  ASSERT_EQ(solver.analyze(matrix), SolverStatus::success);
  ASSERT_EQ(solver.factorize(matrix), SolverStatus::success);
  const VectorX rhs = VectorX::LinSpaced(n, -2.0, 1.0);
  VectorX solution;
  ASSERT_EQ(solver.solve(rhs, solution), SolverStatus::success);
  EXPECT_LT((solution - dense.partialPivLu().solve(rhs)).cwiseAbs().maxCoeff(), 1e-13);
}

TEST(BandedSolvers, ReportTheBandwidthOfThePattern) {
  const SparseMatrix matrix = random_banded(50, 5, false, 1);
  BandedLuSolver lu;
  ASSERT_EQ(lu.analyze(matrix), SolverStatus::success);
  EXPECT_EQ(lu.bandwidth().lower, 5);
  EXPECT_EQ(lu.bandwidth().upper, 5);
  BandedCholeskySolver cholesky;
  ASSERT_EQ(cholesky.analyze(random_banded(50, 3, true, 1)), SolverStatus::success);
  EXPECT_EQ(cholesky.half_bandwidth(), 3);
}

TEST(BandedSolvers, StatusReportsMisuseAndIndefiniteMatrices) {
  BandedCholeskySolver cholesky;
  SparseMatrix matrix = random_banded(20, 2, true, 5);
  VectorX x;
  EXPECT_EQ(cholesky.factorize(matrix), SolverStatus::not_analyzed);
  EXPECT_EQ(cholesky.solve(VectorX::Ones(20), x), SolverStatus::not_analyzed);
  ASSERT_EQ(cholesky.analyze(matrix), SolverStatus::success);
  matrix.coeffRef(7, 7) = -100.0;
  EXPECT_EQ(cholesky.factorize(matrix), SolverStatus::not_positive_definite);
  BandedLuSolver lu;
  SparseMatrix singular = random_banded(20, 2, false, 5);
  singular.coeffs().setZero();
  ASSERT_EQ(lu.analyze(singular), SolverStatus::success);
  EXPECT_EQ(lu.factorize(singular), SolverStatus::singular);
  EXPECT_EQ(lu.factorize(random_banded(21, 2, false, 5)), SolverStatus::pattern_mismatch);
}

TEST(SparseMatrixHelpers, AsymmetryMeasure) {
  EXPECT_EQ(relative_asymmetry(random_banded(30, 3, true, 2)), 0.0);
  EXPECT_GT(relative_asymmetry(random_banded(30, 3, false, 2)), 0.01);
}

}  // namespace
}  // namespace ancat::linalg
