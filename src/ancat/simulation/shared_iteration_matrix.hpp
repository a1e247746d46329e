#pragma once
/// \file
/// The catenary's iteration matrix A₀ at the nominal step, factorised once and shared by runs that
/// step together (batched runs, issue #14; ADR 0006). Runs on the same linearised catenary with
/// the same damping, time step and scheme have the same A₀ — the speed and the pantographs'
/// forces enter only the residual. Each member run queues its solves here; once every member that
/// currently uses the shared factor has queued one, all are solved in one pass over the factor
/// (LinearSolver::solve_block), so the factor's bytes are read once for k runs instead of k times.
/// A member that needs another step length (a contact event, the last step) factorises its own
/// matrix and stands aside until it comes back to the nominal step. Every solve is bitwise the
/// one the run would do alone, so results never depend on who shares or on thread timing.

#include <condition_variable>
#include <memory>
#include <mutex>
#include <vector>

#include "ancat/core/types.hpp"
#include "ancat/linalg/sparse_matrix.hpp"
#include "ancat/simulation/fused_matrices.hpp"
#include "ancat/simulation/iteration_matrix.hpp"

namespace ancat::simulation {

/// A₀ shared by `members` runs, each on its own thread with a Member.
class SharedIterationMatrix {
 public:
  /// For `members` runs; each holds one Member for its whole life (counted as using the shared
  /// factor from the start, so that the first solves wait for every member to get going).
  explicit SharedIterationMatrix(int members);
  SharedIterationMatrix(const SharedIterationMatrix&) = delete;
  SharedIterationMatrix& operator=(const SharedIterationMatrix&) = delete;

  /// Offers a member's iteration matrix (c_K·K + c_M·M values and C on the system's pattern, the
  /// moving DOFs of `held`, the coefficients c_K, c_C, c_M). The first offer is factorised and
  /// becomes the shared A₀; a later offer with the same coefficients is accepted without work
  /// (its pattern, held DOFs, symmetry, precision and values must be the same: std::logic_error
  /// otherwise). Returns false for other
  /// coefficients or a singular A₀: the member then factorises its own and stands aside.
  bool adopt(const linalg::SparseMatrix& pattern, const std::vector<char>& held, bool symmetric,
             const std::vector<double>& stiffness_and_mass, const linalg::SparseMatrix& damping, double c_K,
             double c_C, double c_M, linalg::FactorPrecision precision = linalg::FactorPrecision::double_precision);
  /// dx = A₀⁻¹·r on the moving DOFs (full-length vectors; the other entries of dx are left alone),
  /// solved together with the other members' pending solves. Only by an active Member after
  /// adopt() == true.
  void solve(const VectorX& r, VectorX& dx);
  /// dx[i] = A₀⁻¹·r[i] at once, without waiting for the other members (the shared factor is read
  /// only after adoption, so members may do this concurrently); `block` is the caller's scratch.
  /// Only by an active Member after adopt() == true.
  void solve_many_now(const std::vector<const VectorX*>& r, const std::vector<VectorX*>& dx,
                      std::vector<double>& block) const {
    matrix_->solve_many(r, dx, block);
  }
  /// The local solve of the shared factor (CatenaryIterationMatrix::solve_local), at once: members
  /// may call it concurrently. Only by an active Member after adopt() == true.
  bool solve_local_now(const std::vector<std::pair<Index, double>>& b, linalg::WindowedVector& column) const {
    return matrix_->solve_local(b, column);
  }
  /// out += M·a + C·v + K·d with `fused` (every member's fused matrices are the same; checked at a
  /// member's first pass), evaluated together with the other members' pending passes in one read
  /// of the matrices (FusedMatrices::multiply_add_many). Only by an active Member.
  void pass(const FusedMatrices& fused, const VectorX& a, const VectorX& v, const VectorX& d, VectorX& out);

  /// One run's membership: active (its solves come here) or aside (it uses its own factor);
  /// the destructor stands aside for good, so a run that ends or throws never blocks the others.
  class Member final : public FusedPass {
   public:
    /// A member of `shared`, active.
    explicit Member(SharedIterationMatrix& shared);
    ~Member() override;
    Member(const Member&) = delete;
    Member& operator=(const Member&) = delete;
    /// The shared matrix.
    SharedIterationMatrix& shared() const { return shared_; }
    /// True while the member's solves go to the shared factor.
    bool active() const { return active_; }
    /// Works with its own factor for a while (no effect when aside).
    void stand_aside();
    /// Back on the shared factor (no effect when active).
    void rejoin();
    /// The fused pass: shared while active, directly while aside.
    void multiply_add(const FusedMatrices& matrices, const VectorX& a, const VectorX& v, const VectorX& d,
                      VectorX& out) override;

   private:
    SharedIterationMatrix& shared_;
    bool active_ = true;
  };
  /// Solves served so far, and passes over the factor they took (for benchmarks).
  long solves() const;
  /// Passes over the factor so far.
  long passes() const;

 private:
  struct Request {
    const VectorX* r = nullptr;  // a solve: r → dx
    VectorX* dx = nullptr;
    const FusedMatrices* fused = nullptr;  // a pass: out += M·a + C·v + K·d
    const VectorX *a = nullptr, *v = nullptr, *d = nullptr;
    VectorX* out = nullptr;
    bool done = false;
  };
  void wait_for(Request& request, std::unique_lock<std::mutex>& lock);
  void run_pending();  // with mutex_ held: solves every pending request, wakes their members
  void stand_aside();
  void rejoin();

  mutable std::mutex mutex_;
  std::condition_variable solved_;
  int active_;  // members using the shared factor now
  std::vector<Request*> pending_;
  std::unique_ptr<CatenaryIterationMatrix> matrix_;
  bool factorized_ = false;
  double c_K_ = 0.0, c_C_ = 0.0, c_M_ = 0.0;
  std::vector<double> stiffness_and_mass_, damping_;  // the adopted values (offers are checked)
  std::vector<int> outer_, inner_;                    // the adopted pattern (CSC indices)
  std::vector<char> held_;                            // the adopted held DOFs
  bool symmetric_ = false;                            // the adopted factor's kind (Cholesky / LU)
  linalg::FactorPrecision precision_ = linalg::FactorPrecision::double_precision;  // the adopted factor's
  std::vector<double> block_;                         // the pending right-hand sides, interleaved
  long solves_ = 0, passes_ = 0;
  const FusedMatrices* checked_fused_ = nullptr;       // the first member's (the reference)
  std::vector<const FusedMatrices*> verified_fused_;  // members' matrices found equal to it
};

}  // namespace ancat::simulation
