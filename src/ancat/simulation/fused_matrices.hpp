#pragma once
/// \file
/// Mass, damping and stiffness on one sparsity pattern, multiplied in one pass:
/// out += M·a + C·v (+ K·d). The three values of an entry sit side by side, and when all three
/// matrices are symmetric only the lower triangle is stored and each entry updates two rows, so a
/// step residual reads a quarter of the memory of three separate products (the pass is memory
/// bound at 10⁵ DOFs).
///
/// Rayleigh form (with K): when C = α·M + β·K + E with E a few entries (constant Rayleigh damping;
/// E: the droppers, whose damping comes from their full tangent while the linearised K holds their
/// taut stiffness), the pass evaluates M·(a + α·v) + K·(d + β·v) + E·v: two values per stored entry
/// instead of three, four products per entry instead of six (the pass is bound by its instructions,
/// not its bytes: ADR 0006). C·v then differs from the assembled product by round-off only.
///
/// Column panels (all entries stored: the non-symmetric damping of the seed's spatial model):
/// consecutive columns with (nearly) the same rows — a node's DOFs — are stored as one dense panel,
/// row by row, and each row of a panel is one product of short vectors (two lanes at a time)
/// instead of one gathered product per entry (ADR 0006). Under mixed precision the panels hold M
/// and C rounded to float and K in double (32 instead of 48 bytes per lane pair and row).

#include <vector>

#include "ancat/dynamics/second_order_problem.hpp"
#include "ancat/linalg/sparse_matrix.hpp"

namespace ancat::simulation {

/// M, C and optionally K (same compressed pattern) for fused products.
class FusedMatrices {
  template <int K>
  friend struct FusedPassKernel;

 public:
  FusedMatrices() = default;
  /// Packs the matrices; `stiffness` may be null. Symmetric storage is chosen when every matrix is
  /// symmetric to 1e-12 of its largest entry, unless `allow_symmetric` is false.
  /// With `allow_rayleigh_form` and K, the Rayleigh form is used where the damping fits it (above).
  FusedMatrices(const linalg::SparseMatrix& mass, const linalg::SparseMatrix& damping,
                const linalg::SparseMatrix* stiffness, bool allow_symmetric = true, bool allow_rayleigh_form = true);
  /// out += M·a + C·v + K·d (d is ignored without K); the vectors may be longer than the matrices.
  void multiply_add(const VectorX& a, const VectorX& v, const VectorX& d, VectorX& out) const;
  /// The vectors of multiply_add given as the blends of a step from (q₀, v₀, a₀) to its predictor
  /// (positions q₁, a₁ = a₀): a = αm·a₀ + (1 − αm)·a₁ (a₀ when αm = 0), v = αf·v₀ + (1 − αf)·v₁,
  /// d = αf·q₀ + (1 − αf)·q₁ − q_s, each entry as those vector expressions evaluate it.
  struct PredictedBlends {
    const double* q0;                 ///< positions at t₀
    const double* v0;                 ///< velocities at t₀
    const double* a0;                 ///< accelerations at t₀
    const double* q1;                 ///< predicted positions at t₁ (null: computed, see q1_out)
    const double* q_static;           ///< linearisation point q_s
    dynamics::Predictor predictor;    ///< v₁ of the predictor
    double alpha_m;                   ///< αm
    double alpha_f;                   ///< αf
    /// When q1 is null: where the pass writes the predicted positions it computes from the state at
    /// t₀ (predictor.q_base(q₀, v₀, a₀) + predictor.c_q·a₀, every one of the size() entries).
    double* q1_out = nullptr;
    /// How many entries of q1_out are written (−1: size()); the pass reads no entry past them.
    Index q1_count = -1;
  };
  /// out += M·a + C·v + K·d with the blends evaluated in the pass, a block of columns at a time
  /// into a small buffer (no blended vector is written or read): bitwise multiply_add of the
  /// written-out blends.
  void multiply_add_predicted(const PredictedBlends& blends, VectorX& out) const;
  /// The same for several vector sets in one pass over the matrices (batched runs): for each r,
  /// *out[r] += M·*a[r] + C·*v[r] + K·*d[r], bitwise what multiply_add gives for that set.
  void multiply_add_many(const std::vector<const VectorX*>& a, const std::vector<const VectorX*>& v,
                         const std::vector<const VectorX*>& d, const std::vector<VectorX*>& out) const;
  /// An off-diagonal entry under mixed precision: M and C rounded to float, K kept in double (the
  /// stiffness' large entries cancel in K·d: rounded, they would excite the line; ADR 0006).
  struct MixedEntry {
    float m;   ///< mass (kg), rounded
    float c;   ///< damping (N·s/m), rounded
    double k;  ///< stiffness (N/m), exact
    /// Entry for entry equality.
    bool operator==(const MixedEntry& other) const = default;
  };
  /// Stores the M and C values rounded to float (mixed precision: the products and sums stay in
  /// double; the pass by columns reads 20 instead of 28 bytes per stored entry and keeps the
  /// diagonal in double, the panels round the diagonal too). Not for the Rayleigh form, and once
  /// rounded there is no way back to double (std::logic_error): build with allow_rayleigh_form = false.
  void use_single_precision(bool single);
  /// True when the damping is applied in the Rayleigh form (above).
  bool rayleigh_form() const { return rayleigh_; }
  /// Off-diagonal entries of C that the Rayleigh form adds on their own (E above).
  std::size_t rayleigh_extra_entries() const { return extra_values_.size(); }
  /// Lets the all-entries pass run on column panels (above; the default where it applies) or keeps
  /// the pass by columns (`false`: the previous kernel, for benchmarks that compare the two).
  void use_panels(bool panels);
  /// True when the pass runs on column panels.
  bool panels() const { return !panels_.empty(); }
  /// True when the off-diagonal M and C values are read in single precision.
  bool single_precision() const { return single_; }
  /// True when M, C and K are all symmetric (the iteration matrix is: a Cholesky factor serves).
  bool symmetric() const { return symmetric_; }
  /// True when both hold the same matrices (entry for entry).
  bool operator==(const FusedMatrices& other) const = default;

 private:
  bool symmetric_ = true;
  bool lower_ = true;      // only the lower triangle is stored (symmetric_, or the Rayleigh form)
  bool rayleigh_ = false;  // values_ hold (m, k) pairs; C = α·M + β·K + E
  bool has_stiffness_ = false;
  bool single_ = false;      // M and C rounded to float (mixed_values_, or panel_mixed_)
  bool panels_off_ = false;  // use_panels(false): the pass by columns, whatever the precision
  Index size_ = 0;
  std::vector<double> diagonal_;  // (m, c, k) of each diagonal entry
  std::vector<int> columns_;      // the columns with a stored entry (held DOFs' are empty: skipped)
  std::vector<int> block_end_;    // per block of kBlockColumns of columns_: 1 + the last row it reads
  static constexpr std::size_t kBlockColumns = 256;
  std::vector<int> outer_;        // column starts of the stored off-diagonal entries
  std::vector<int> inner_;        // their rows
  std::vector<double> values_;    // (m, c, k) of each stored off-diagonal entry; (m, k) in the Rayleigh form
                                  // (empty while the column panels hold them)
  std::vector<MixedEntry> mixed_values_;  // the same with M, C rounded, when single precision (empty while
                                          // the panels hold them)
  /// A column panel: `width` (1–4) consecutive entries of columns_ from `slot`, their rows
  /// panel_rows_[row_begin, row_end) (diagonal included), and per row `pairs` (1 or 2) lane pairs
  /// of (m, m), (c, c)[, (k, k)] from panel_values_[value_begin] (missing entries and lanes: 0).
  struct Panel {
    int slot = 0, width = 0, pairs = 0, row_begin = 0, row_end = 0;
    std::size_t value_begin = 0;
    bool operator==(const Panel& other) const = default;
  };
  std::vector<Panel> panels_;
  std::vector<int> panel_rows_;
  std::vector<double> panel_values_;
  /// A lane pair of one panel row under mixed precision: (m, m) and (c, c) rounded, (k, k) exact.
  struct MixedPair {
    float m[2];
    float c[2];
    double k[2];
    bool operator==(const MixedPair& other) const = default;
  };
  std::vector<MixedPair> panel_mixed_;  // in place of panel_values_ under single_ (value_begin counts pairs)
  std::vector<std::size_t> panel_block_;  // per block of about kBlockColumns columns: its first panel (+ the end)
  std::vector<int> panel_block_end_;      // per such block: 1 + the last vector entry it reads
  double alpha_ = 0.0, beta_ = 0.0;              // Rayleigh form: C = α·M + β·K + E
  std::vector<int> extra_column_, extra_row_;     // E by columns (both triangles, diagonal included);
  std::vector<double> extra_values_;             // extra_column_ ends with the sentinel size_

  bool fit_rayleigh_form(const linalg::SparseMatrix& mass, const linalg::SparseMatrix& damping,
                         const linalg::SparseMatrix& stiffness);
  void rayleigh_vectors(const double* a, const double* v, const double* d, Index count, double* u, double* w) const;
  void multiply_add_rayleigh(std::size_t first, std::size_t last, const double* u, const double* w, const double* v,
                             Index offset, double* out) const;

  /// Builds the column panels (where they apply) from the matrices given, else from values_.
  void build_panels(const linalg::SparseMatrix* mass = nullptr, const linalg::SparseMatrix* damping = nullptr,
                    const linalg::SparseMatrix* stiffness = nullptr);
  void release_panels();  // back to the values by columns
  /// out[r] += the panels [first, last) of M·a[r] + C·v[r] + K·d[r] for K sets (vectors from `offset`
  /// on, as multiply_add_columns); each set is summed as it is alone.
  template <int K>
  void multiply_add_panels(std::size_t first, std::size_t last, const double* const* a, const double* const* v,
                           const double* const* d, Index offset, double* const* out) const;

  template <class T>
  void multiply_add_with(const T* values, const VectorX& a, const VectorX& v, const VectorX& d, VectorX& out) const;
  template <class T>
  void multiply_add_columns(const T* values, std::size_t first, std::size_t last, const double* a, const double* v,
                            const double* d, Index offset, double* out) const;
};

/// Who evaluates a fused pass: the matrices themselves, or a batch that serves several runs' passes
/// in one read of the matrices (shared_iteration_matrix.hpp).
class FusedPass {
 public:
  virtual ~FusedPass() = default;
  /// out += M·a + C·v + K·d with `matrices` (as FusedMatrices::multiply_add).
  virtual void multiply_add(const FusedMatrices& matrices, const VectorX& a, const VectorX& v, const VectorX& d,
                            VectorX& out) = 0;
};

}  // namespace ancat::simulation
