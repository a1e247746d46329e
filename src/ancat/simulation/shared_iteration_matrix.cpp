#include "ancat/simulation/shared_iteration_matrix.hpp"

#include <algorithm>
#include <stdexcept>

namespace ancat::simulation {

SharedIterationMatrix::SharedIterationMatrix(int members) : active_(members) {}

bool SharedIterationMatrix::adopt(const linalg::SparseMatrix& pattern, const std::vector<char>& held, bool symmetric,
                                  const std::vector<double>& stiffness_and_mass, const linalg::SparseMatrix& damping,
                                  double c_K, double c_C, double c_M, linalg::FactorPrecision precision) {
  const std::lock_guard<std::mutex> guard(mutex_);
  const double* c = damping.valuePtr();
  const int* outer = pattern.outerIndexPtr();
  const int* inner = pattern.innerIndexPtr();
  if (!matrix_) {
    matrix_ = std::make_unique<CatenaryIterationMatrix>(pattern, held, symmetric, precision);
    precision_ = precision;
    outer_.assign(outer, outer + pattern.outerSize() + 1);
    inner_.assign(inner, inner + pattern.nonZeros());
    held_ = held;
    symmetric_ = symmetric;
    factorized_ = matrix_->factorize(stiffness_and_mass, damping, c_C);
    c_K_ = c_K;
    c_C_ = c_C;
    c_M_ = c_M;
    stiffness_and_mass_ = stiffness_and_mass;
    damping_.assign(c, c + damping.nonZeros());
  } else if (c_K != c_K_ || c_C != c_C_ || c_M != c_M_) {
    return false;
  } else if (precision != precision_ || symmetric != symmetric_ || held != held_ ||
             !std::equal(outer_.begin(), outer_.end(), outer, outer + pattern.outerSize() + 1) ||
             !std::equal(inner_.begin(), inner_.end(), inner, inner + pattern.nonZeros()) ||
             stiffness_and_mass != stiffness_and_mass_ ||
             !std::equal(damping_.begin(), damping_.end(), c, c + damping.nonZeros())) {
    throw std::logic_error("SharedIterationMatrix: a member's iteration matrix differs from the shared one");
  }
  return factorized_;
}

void SharedIterationMatrix::run_pending() {
  // Every active member waits. When some wait on a pass and others on a solve, only the passes
  // are served: those members then come to their solves, and all solve together — so the members
  // stay in step (pass, solve, pass, ...) and every batch holds them all.
  bool any_pass = false;
  for (const Request* request : pending_) any_pass = any_pass || request->fused != nullptr;
  std::vector<const VectorX*> rhs, a, v, d;
  std::vector<VectorX*> dx, out;
  const FusedMatrices* fused = nullptr;
  std::vector<Request*> served, kept;
  for (Request* request : pending_) {
    if (any_pass != (request->fused != nullptr)) {
      kept.push_back(request);
      continue;
    }
    served.push_back(request);
    if (request->fused) {
      fused = request->fused;
      a.push_back(request->a);
      v.push_back(request->v);
      d.push_back(request->d);
      out.push_back(request->out);
    } else {
      rhs.push_back(request->r);
      dx.push_back(request->dx);
    }
  }
  if (fused) {
    fused->multiply_add_many(a, v, d, out);
  } else {
    matrix_->solve_many(rhs, dx, block_);
    solves_ += static_cast<long>(rhs.size());
    passes_ += 1 + (static_cast<long>(rhs.size()) - 1) / linalg::kBlockWidth;
  }
  for (Request* request : served) request->done = true;
  pending_ = std::move(kept);
  solved_.notify_all();
}

void SharedIterationMatrix::wait_for(Request& request, std::unique_lock<std::mutex>& lock) {
  pending_.push_back(&request);
  if (static_cast<int>(pending_.size()) >= active_) run_pending();  // may serve the others only
  solved_.wait(lock, [&request] { return request.done; });
}

void SharedIterationMatrix::solve(const VectorX& r, VectorX& dx) {
  std::unique_lock<std::mutex> lock(mutex_);
  Request request;
  request.r = &r;
  request.dx = &dx;
  wait_for(request, lock);
}

void SharedIterationMatrix::pass(const FusedMatrices& fused, const VectorX& a, const VectorX& v, const VectorX& d,
                                 VectorX& out) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!checked_fused_) checked_fused_ = &fused;
  if (&fused != checked_fused_ && std::find(verified_fused_.begin(), verified_fused_.end(), &fused) == verified_fused_.end()) {
    if (!(fused == *checked_fused_))
      throw std::logic_error("SharedIterationMatrix: a member's fused matrices differ from the shared ones");
    verified_fused_.push_back(&fused);
  }
  Request request;
  request.fused = &fused;
  request.a = &a;
  request.v = &v;
  request.d = &d;
  request.out = &out;
  wait_for(request, lock);
}

void SharedIterationMatrix::stand_aside() {
  const std::lock_guard<std::mutex> guard(mutex_);
  --active_;
  if (!pending_.empty() && static_cast<int>(pending_.size()) >= active_) run_pending();
}

void SharedIterationMatrix::rejoin() {
  const std::lock_guard<std::mutex> guard(mutex_);
  ++active_;
}

SharedIterationMatrix::Member::Member(SharedIterationMatrix& shared) : shared_(shared) {}

SharedIterationMatrix::Member::~Member() {
  if (active_) shared_.stand_aside();
}

void SharedIterationMatrix::Member::stand_aside() {
  if (!active_) return;
  active_ = false;
  shared_.stand_aside();
}

void SharedIterationMatrix::Member::multiply_add(const FusedMatrices& matrices, const VectorX& a, const VectorX& v,
                                                 const VectorX& d, VectorX& out) {
  if (active_)
    shared_.pass(matrices, a, v, d, out);
  else
    matrices.multiply_add(a, v, d, out);
}

void SharedIterationMatrix::Member::rejoin() {
  if (active_) return;
  active_ = true;
  shared_.rejoin();
}

long SharedIterationMatrix::solves() const {
  const std::lock_guard<std::mutex> guard(mutex_);
  return solves_;
}

long SharedIterationMatrix::passes() const {
  const std::lock_guard<std::mutex> guard(mutex_);
  return passes_;
}

}  // namespace ancat::simulation
